// The GUD host (probe, modeset, damage, strips, LZ4, flags, errors, retry, replug) against
// the simulated GUD display through the in-process bridge: the unit tier, no libusb.
#include "driver/usb/gud_transport.h"

#include <gtest/gtest.h>

#include "driver/encode.h"
#include "driver/frame_pump.h"
#include "driver/presets.h"
#include "sim/bridge/in_process_link.h"
#include "sim/gud/gud_display.h"
#include "sim/usb/fault_injector.h"
#include "tests/testing/gud_fixtures.h"

namespace phosphor::usb {
namespace {

using sim::gud_sim::GudDisplayConfig;
using sim::gud_sim::GudUsbDevice;
using sim::usb::Fault;
using sim::usb::FaultInjector;

struct Rig {
  explicit Rig(GudDisplayConfig config, std::optional<DisplaySpec> expected = std::nullopt) {
    gud = std::make_shared<GudUsbDevice>(std::move(config));
    faults = std::make_shared<FaultInjector>(gud);
    bus = std::make_unique<sim::bridge::InProcessBus>(faults);
    GudTransportOptions o;
    o.display = std::move(expected);
    o.scheme = "sim";
    transport = std::make_unique<GudTransport>(bus->opener(), o);
  }
  sim::gud_sim::GudDisplay& display() { return gud->display(); }

  std::shared_ptr<GudUsbDevice> gud;
  std::shared_ptr<FaultInjector> faults;
  std::unique_ptr<sim::bridge::InProcessBus> bus;
  std::unique_ptr<GudTransport> transport;
};

GudDisplayConfig config_for(const DisplaySpec& spec) {
  GudDisplayConfig c;
  c.spec = spec;
  return c;
}

Rect full(const LevelFrame& f) { return {0, 0, f.width(), f.height()}; }

TEST(GudTransport, ProbesAndEnablesLikeTheLinuxHost) {
  GudDisplayConfig c = config_for(testing::oled_128x64());
  c.connector_properties = {{gud::kPropBacklightBrightness, 80}};
  c.plane_properties = {{gud::kPropRotation, gud::kRotation0 | gud::kRotation180}};
  Rig rig(c);
  ASSERT_TRUE(rig.transport->connect().ok());
  EXPECT_EQ(rig.transport->name(), "sim:1d50:614d");
  EXPECT_EQ(rig.transport->format(), gud::kFormatR1);
  EXPECT_EQ(rig.transport->display().width, 128);
  EXPECT_EQ(rig.transport->display().level_count(), 2);
  EXPECT_EQ(rig.transport->info().bulk_endpoint, 0x03);
  EXPECT_TRUE(rig.display().controller_enabled());
  EXPECT_TRUE(rig.display().display_enabled());
  auto state = rig.display().committed_state();
  ASSERT_TRUE(state);
  EXPECT_EQ(state->mode.hdisplay, 128);
  // Connector property with its value, then the plane's rotation set to 0°.
  ASSERT_EQ(state->properties.size(), 2u);
  EXPECT_EQ(state->properties[0], (gud::Property{gud::kPropBacklightBrightness, 80}));
  EXPECT_EQ(state->properties[1], (gud::Property{gud::kPropRotation, gud::kRotation0}));
}

TEST(GudTransport, FrameArrivesBitIdenticalOnR1AndR8) {
  for (const DisplaySpec& spec : {testing::oled_128x64(), testing::epd4_800x480(), testing::crt_1024x768()}) {
    Rig rig(config_for(spec), spec);
    const LevelFrame frame = testing::test_pattern(spec.width, spec.height, spec.level_count(), 7);
    ASSERT_TRUE(rig.transport->push(frame, full(frame)).ok()) << spec.name;
    EXPECT_EQ(rig.transport->format(), spec.level_count() == 2 ? gud::kFormatR1 : gud::kFormatR8);
    EXPECT_EQ(rig.display().levels(), frame) << spec.name;
    // And the display model holds it in the display's own storage and layout.
    EXPECT_EQ(decode(spec, rig.display().model().framebuffer()), frame) << spec.name;
  }
}

TEST(GudTransport, EveryPresetReceivesTheFrameInItsOwnStorageAndLayout) {
  for (const DisplaySpec& spec : display_presets()) {
    Rig rig(config_for(spec), spec);
    const LevelFrame frame =
        spec.is_colour()
            ? testing::colour_test_pattern(spec.width, spec.height,
                                           {spec.components[0].levels.levels(), spec.components[1].levels.levels(),
                                            spec.components[2].levels.levels()},
                                           13)
            : testing::test_pattern(spec.width, spec.height, spec.level_count(), 13);
    const Status s = rig.transport->push(frame, full(frame));
    ASSERT_TRUE(s.ok()) << spec.name << ": " << s.to_string();
    EXPECT_EQ(rig.display().levels(), frame) << spec.name;
    EXPECT_EQ(decode(spec, rig.display().model().framebuffer()), frame) << spec.name;
  }
}

TEST(GudTransport, OnlyTheDamageIsSentAndAnUnchangedFrameSendsNothing) {
  const DisplaySpec spec = testing::paper_800x480();
  Rig rig(config_for(spec), spec);
  LevelFrame frame = testing::test_pattern(800, 480, 2, 3);
  ASSERT_TRUE(rig.transport->push(frame, full(frame)).ok());
  const uint64_t bytes_after_first = rig.transport->stats().flush.bulk_bytes;
  EXPECT_EQ(bytes_after_first, 100u * 480);

  frame.at(13, 100) ^= 1;
  frame.at(20, 103) ^= 1;
  ASSERT_TRUE(rig.transport->push(frame, *damage(rig.display().levels(), frame)).ok());
  auto sb = rig.display().last_set_buffer();
  ASSERT_TRUE(sb);
  // x is aligned down to the R1 byte: 13 → 8; the rectangle ends at 21.
  EXPECT_EQ(sb->x, 8u);
  EXPECT_EQ(sb->y, 100u);
  EXPECT_EQ(sb->width, 13u);
  EXPECT_EQ(sb->height, 4u);
  EXPECT_EQ(sb->length, 2u * 4);
  EXPECT_EQ(rig.transport->stats().flush.bulk_bytes - bytes_after_first, 8u);
  EXPECT_EQ(rig.display().levels(), frame);

  const uint64_t strips = rig.display().stats().strips_completed;
  const uint64_t controls = rig.display().stats().control_requests;
  ASSERT_TRUE(rig.transport->push(frame, Rect{}).ok());
  EXPECT_EQ(rig.display().stats().strips_completed, strips);
  EXPECT_EQ(rig.display().stats().control_requests, controls);
  EXPECT_EQ(rig.transport->stats().unchanged, 1u);
}

TEST(GudTransport, StripsFitTheDeviceBuffer) {
  GudDisplayConfig c = config_for(testing::crt_1024x768());
  c.max_buffer_size = 1024 * 100 + 17;  // 100 rows of R8 and a bit
  Rig rig(c, c.spec);
  const LevelFrame frame = testing::test_pattern(1024, 768, 256, 5);
  ASSERT_TRUE(rig.transport->push(frame, full(frame)).ok());
  EXPECT_EQ(rig.display().stats().set_buffers, 8u);  // ceil(768 / 100)
  EXPECT_EQ(rig.display().levels(), frame);
}

TEST(GudTransport, BufferSmallerThanOneRowIsANamedError) {
  GudDisplayConfig c = config_for(testing::crt_1024x768());
  c.max_buffer_size = 1000;
  Rig rig(c, c.spec);
  const LevelFrame frame = testing::test_pattern(1024, 768, 256, 5);
  const Status s = rig.transport->push(frame, full(frame));
  EXPECT_EQ(s.code, ErrorCode::kLimit) << s.to_string();
  EXPECT_NE(s.detail.find("smaller than one row"), std::string::npos);
}

TEST(GudTransport, Lz4IsUsedWhenOfferedAndDecodesExactly) {
  GudDisplayConfig c = config_for(testing::crt_1024x768());
  c.lz4 = true;
  Rig rig(c, c.spec);
  LevelFrame frame(1024, 768, 1, 0);
  for (int y = 0; y < 768; ++y)
    for (int x = 0; x < 1024; ++x) frame.at(x, y) = static_cast<uint8_t>((x / 64 + y / 48) % 256);
  ASSERT_TRUE(rig.transport->push(frame, full(frame)).ok());
  EXPECT_GT(rig.display().stats().lz4_strips, 0u);
  EXPECT_LT(rig.transport->stats().flush.bulk_bytes, rig.transport->stats().flush.wire_bytes / 10);
  EXPECT_EQ(rig.display().levels(), frame);
}

TEST(GudTransport, IncompressibleStripsGoRaw) {
  GudDisplayConfig c = config_for(testing::oled_128x64());
  c.lz4 = true;
  Rig rig(c, c.spec);
  const LevelFrame frame = testing::test_pattern(128, 64, 2, 11);
  ASSERT_TRUE(rig.transport->push(frame, full(frame)).ok());
  EXPECT_EQ(rig.display().levels(), frame);
  EXPECT_EQ(rig.transport->stats().flush.lz4_strips, 0u);
  EXPECT_EQ(rig.transport->stats().flush.bulk_bytes, rig.transport->stats().flush.wire_bytes);
}

TEST(GudTransport, FullUpdateSendsWholeFramesWithoutSetBuffer) {
  GudDisplayConfig c = config_for(testing::oled_128x64());
  c.flags = gud::kDisplayFlagFullUpdate;
  Rig rig(c, c.spec);
  LevelFrame frame = testing::test_pattern(128, 64, 2, 1);
  ASSERT_TRUE(rig.transport->push(frame, full(frame)).ok());
  frame.at(5, 5) ^= 1;
  ASSERT_TRUE(rig.transport->push(frame, {5, 5, 1, 1}).ok());
  EXPECT_EQ(rig.display().stats().set_buffers, 0u);
  EXPECT_EQ(rig.display().stats().strips_completed, 2u);
  EXPECT_EQ(rig.transport->stats().flush.bulk_bytes, 2u * 16 * 64);
  EXPECT_EQ(rig.display().levels(), frame);
}

TEST(GudTransport, StatusOnSetReadsStatusAfterEverySetAndReportsRejections) {
  GudDisplayConfig c = config_for(testing::oled_128x64());
  c.flags = gud::kDisplayFlagStatusOnSet;
  Rig rig(c, c.spec);
  ASSERT_TRUE(rig.transport->connect().ok());
  // The device cannot stall SET_BUFFER; it only says BUSY through GET_STATUS.
  rig.display().fail_next(gud::kReqSetBuffer, gud::kStatusBusy, 2);
  const LevelFrame frame = testing::test_pattern(128, 64, 2, 2);
  const Status s = rig.transport->push(frame, full(frame));
  EXPECT_EQ(s.code, ErrorCode::kBusy) << s.to_string();
  EXPECT_NE(s.detail.find("GUD_STATUS_BUSY"), std::string::npos);
  EXPECT_NE(s.detail.find("retried once"), std::string::npos);
  // The damage was kept: the next push delivers it although it brings no new change.
  ASSERT_TRUE(rig.transport->push(frame, Rect{}).ok());
  EXPECT_EQ(rig.display().levels(), frame);
}

TEST(GudTransport, OneBusyIsRetriedOnceWithSetBufferResent) {
  Rig rig(config_for(testing::oled_128x64()));
  ASSERT_TRUE(rig.transport->connect().ok());
  rig.display().fail_next(gud::kReqSetBuffer, gud::kStatusBusy, 1);
  const LevelFrame frame = testing::test_pattern(128, 64, 2, 2);
  ASSERT_TRUE(rig.transport->push(frame, full(frame)).ok());
  EXPECT_EQ(rig.transport->stats().retries, 1u);
  EXPECT_EQ(rig.display().levels(), frame);
}

TEST(GudTransport, StateCheckRejectionNamesTheStatus) {
  Rig rig(config_for(testing::oled_128x64()));
  rig.display().fail_next(gud::kReqSetStateCheck, gud::kStatusInvalidParameter);
  const Status s = rig.transport->connect();
  EXPECT_EQ(s.code, ErrorCode::kUnsupported);
  EXPECT_NE(s.detail.find("SET_STATE_CHECK"), std::string::npos) << s.detail;
  EXPECT_NE(s.detail.find("GUD_STATUS_INVALID_PARAMETER"), std::string::npos);
}

TEST(GudTransport, UnplugIsNamedAndReplugReplaysTheLatestFrame) {
  const DisplaySpec spec = testing::oled_128x64();
  Rig rig(config_for(spec), spec);
  LevelFrame a = testing::test_pattern(128, 64, 2, 1);
  ASSERT_TRUE(rig.transport->push(a, full(a)).ok());
  rig.bus->unplug();
  LevelFrame b = a;
  b.at(0, 0) ^= 1;
  Status s = rig.transport->push(b, {0, 0, 1, 1});
  EXPECT_EQ(s.code, ErrorCode::kNoDevice) << s.to_string();
  EXPECT_FALSE(rig.transport->connected());
  // Still away: named error, the frame kept.
  s = rig.transport->push(b, {0, 0, 1, 1});
  EXPECT_EQ(s.code, ErrorCode::kNotFound) << s.to_string();
  EXPECT_NE(s.detail.find("replayed"), std::string::npos);

  rig.bus->plug();  // the device comes back powered up blank
  EXPECT_FALSE(rig.display().controller_enabled());
  ASSERT_TRUE(rig.transport->push(b, Rect{}).ok());
  EXPECT_EQ(rig.transport->stats().reconnects, 1u);
  EXPECT_EQ(rig.transport->stats().replays, 1u);
  EXPECT_EQ(rig.display().levels(), b);
}

TEST(GudTransport, WrongFrameSizeOrLevelIsInvalidInput) {
  const DisplaySpec spec = testing::oled_128x64();
  Rig rig(config_for(spec), spec);
  LevelFrame small(64, 64, 1, 0);
  EXPECT_EQ(rig.transport->push(small, full(small)).code, ErrorCode::kInvalidInput);
  LevelFrame bad(128, 64, 1, 0);
  bad.at(3, 3) = 2;
  const Status s = rig.transport->push(bad, full(bad));
  EXPECT_EQ(s.code, ErrorCode::kInvalidInput);
  EXPECT_NE(s.detail.find("(3,3)"), std::string::npos);
}

TEST(GudTransport, ExpectedDisplayOfAnotherSizeIsRefusedWithTheFix) {
  Rig rig(config_for(testing::oled_128x64()), testing::paper_800x480());
  const Status s = rig.transport->connect();
  EXPECT_EQ(s.code, ErrorCode::kInvalidInput);
  EXPECT_NE(s.detail.find("128x64"), std::string::npos) << s.detail;
}

TEST(GudTransport, MultiLevelDisplayOnAnR1OnlyDeviceIsUnsupported) {
  GudDisplayConfig c = config_for(testing::epd4_800x480());
  c.formats = {gud::kFormatR1};
  Rig rig(c, c.spec);
  const Status s = rig.transport->connect();
  EXPECT_EQ(s.code, ErrorCode::kUnsupported);
  EXPECT_NE(s.detail.find("needs R8"), std::string::npos) << s.detail;
}

TEST(GudTransport, UnknownFormatCodesAreSkipped) {
  GudDisplayConfig c = config_for(testing::oled_128x64());
  c.formats = {0x02, gud::kFormatR1};  // a private code first
  Rig rig(c, c.spec);
  ASSERT_TRUE(rig.transport->connect().ok());
  EXPECT_EQ(rig.transport->info().unknown_formats, std::vector<uint8_t>{0x02});
  EXPECT_EQ(rig.transport->format(), gud::kFormatR1);
}

TEST(FramePump, KeepsOneFrameInFlightAndCoalescesTheRest) {
  const DisplaySpec spec = testing::oled_128x64();
  Rig rig(config_for(spec), spec);
  ASSERT_TRUE(rig.transport->connect().ok());
  std::vector<LevelFrame> frames;
  for (uint32_t i = 0; i < 30; ++i) frames.push_back(testing::test_pattern(128, 64, 2, i + 1));
  {
    FramePump pump(*rig.transport);
    for (auto& f : frames) pump.submit(f);
    pump.drain();
    const PumpStats st = pump.stats();
    EXPECT_EQ(st.submitted, 30u);
    EXPECT_EQ(st.pushed + st.coalesced, 30u);
    EXPECT_EQ(st.failed, 0u);
    const auto outcomes = pump.take_outcomes();
    ASSERT_EQ(outcomes.size(), 30u);
    for (const auto& o : outcomes) {
      EXPECT_TRUE(o.status.ok());
      if (o.coalesced_into) {
        EXPECT_GT(o.coalesced_into, o.sequence);
      }
    }
    // Submitting the same frame again sends nothing.
    pump.submit(frames.back());
    pump.drain();
    EXPECT_EQ(pump.stats().unchanged, 1u);
  }
  EXPECT_EQ(rig.display().levels(), frames.back());  // the newest frame always lands
}

}  // namespace
}  // namespace phosphor::usb
