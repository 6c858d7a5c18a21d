// The `usb` transport through the real libusb against the simulated GUD display, via
// umockdev's usbdevfs emulation: the frame arrives bit-identical, and every fault a broken
// or hostile device can produce ends in a named error or a recovery.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>

#include "driver/encode.h"
#include "driver/presets.h"
#include "driver/usb/gud_transport.h"
#include "driver/usb/libusb_link.h"
#include "sim/bridge/umockdev_bridge.h"
#include "sim/gud/gud_display.h"
#include "sim/usb/fault_injector.h"
#include "tests/testing/gud_fixtures.h"

namespace phosphor::usb {
namespace {

using sim::gud_sim::GudDisplayConfig;
using sim::gud_sim::GudUsbDevice;
using sim::usb::Fault;
using sim::usb::FaultInjector;
using Kind = sim::usb::Fault::Kind;

Rect full(const LevelFrame& f) { return {0, 0, f.width(), f.height()}; }

class GudUmockdev : public ::testing::Test {
 protected:
  void plug(GudDisplayConfig config, sim::bridge::PlugOptions plug_options = {}) {
    gud = std::make_shared<GudUsbDevice>(std::move(config));
    faults = std::make_shared<FaultInjector>(gud);
    node = bridge.plug(faults, plug_options);
    GudTransportOptions o;
    o.display = gud->display().config().spec;
    o.timeouts = {300, 300};
    transport = std::make_unique<GudTransport>(libusb_opener({gud::kDefaultIds[0], gud::kDefaultIds[1]}), o);
  }
  void plug(const DisplaySpec& spec) {
    GudDisplayConfig c;
    c.spec = spec;
    plug(c);
  }
  // Device state is touched by the bridge's worker thread; read it under its lock.
  LevelFrame on_screen() {
    std::lock_guard lock(bridge.device_mutex());
    return gud->display().levels();
  }
  sim::gud_sim::GudDisplayStats device_stats() {
    std::lock_guard lock(bridge.device_mutex());
    return device_stats_unlocked();
  }
  sim::gud_sim::GudDisplayStats device_stats_unlocked() { return gud->display().stats(); }
  void add_fault(Fault f) {
    std::lock_guard lock(bridge.device_mutex());
    faults->add(std::move(f));
  }
  Status connect_with_descriptor(const gud::DisplayDescriptor& d) {
    plug(testing::oled_128x64());
    add_fault(Fault::on_control(Kind::kReplaceReply, gud::kReqGetDescriptor).times(-1).replying(d.serialize()));
    return transport->connect();
  }

  sim::bridge::UmockdevBridge bridge;
  std::shared_ptr<GudUsbDevice> gud;
  std::shared_ptr<FaultInjector> faults;
  std::string node;
  std::unique_ptr<GudTransport> transport;
};

// ---- done-when: a rendered frame arrives bit-identical through real libusb -----------------

TEST_F(GudUmockdev, BilevelFrameArrivesBitIdenticalAsR1) {
  const DisplaySpec spec = testing::oled_128x64();
  plug(spec);
  const LevelFrame frame = testing::test_pattern(128, 64, 2, 42);
  const Status s = transport->push(frame, full(frame));
  ASSERT_TRUE(s.ok()) << s.to_string();
  EXPECT_EQ(transport->name(), "usb:1d50:614d");
  EXPECT_EQ(transport->format(), gud::kFormatR1);
  EXPECT_EQ(on_screen(), frame);
  std::lock_guard lock(bridge.device_mutex());
  EXPECT_EQ(decode(spec, gud->display().model().framebuffer()), frame);
}

TEST_F(GudUmockdev, FourLevelFrameArrivesBitIdenticalAsR8) {
  plug(testing::epd4_800x480());
  const LevelFrame frame = testing::test_pattern(800, 480, 4, 9);
  ASSERT_TRUE(transport->push(frame, full(frame)).ok());
  EXPECT_EQ(transport->format(), gud::kFormatR8);
  EXPECT_EQ(on_screen(), frame);
}

TEST_F(GudUmockdev, TwoHundredFiftySixLevelFrameArrivesBitIdenticalInStripsWithLz4) {
  GudDisplayConfig c;
  c.spec = testing::crt_1024x768();
  c.lz4 = true;
  c.max_buffer_size = 256 * 1024;
  plug(c);
  LevelFrame frame = testing::test_pattern(1024, 768, 256, 3);
  for (int y = 0; y < 300; ++y)
    for (int x = 0; x < 1024; ++x) frame.at(x, y) = static_cast<uint8_t>(x / 4);  // compressible part
  ASSERT_TRUE(transport->push(frame, full(frame)).ok());
  EXPECT_EQ(on_screen(), frame);
  EXPECT_EQ(device_stats().set_buffers, 3u);  // 768 rows, 256 rows a strip
  EXPECT_GT(device_stats().lz4_strips, 0u);
}

TEST_F(GudUmockdev, Rgb565ColourFrameArrivesBitIdenticalAsRgb565) {
  GudDisplayConfig c;
  c.spec = find_display_preset("rgb565-320x240");
  c.formats = {gud::kFormatXrgb8888, gud::kFormatRgb565, gud::kFormatR8};  // the host picks the exact fit
  plug(c);
  const LevelFrame frame = testing::colour_test_pattern(320, 240, {32, 64, 32}, 5);
  const Status s = transport->push(frame, full(frame));
  ASSERT_TRUE(s.ok()) << s.to_string();
  EXPECT_EQ(transport->format(), gud::kFormatRgb565);
  EXPECT_EQ(on_screen(), frame);
  std::lock_guard lock(bridge.device_mutex());
  EXPECT_EQ(gud->display().committed_state()->format, gud::kFormatRgb565);
  EXPECT_EQ(device_stats_unlocked().bulk_bytes, 320u * 240 * 2);
  // The device's framebuffer holds the preset's own RGB565 words.
  EXPECT_EQ(gud->display().model().framebuffer(), encode(c.spec, frame));
}

TEST_F(GudUmockdev, Xrgb8888ColourFrameArrivesBitIdenticalInLz4Strips) {
  GudDisplayConfig c;
  c.spec = find_display_preset("xrgb8888-800x480");
  c.lz4 = true;
  c.max_buffer_size = 400 * 1024;  // 128 rows of 3200 bytes a strip
  plug(c);
  LevelFrame frame = testing::colour_test_pattern(800, 480, {256, 256, 256}, 11);
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 800; ++x)
      for (int ch = 0; ch < 3; ++ch) frame.at(x, y, ch) = static_cast<uint8_t>(x / 4 + 40 * ch);  // compressible
  ASSERT_TRUE(transport->push(frame, full(frame)).ok());
  EXPECT_EQ(transport->format(), gud::kFormatXrgb8888);
  EXPECT_EQ(on_screen(), frame);
  EXPECT_EQ(device_stats().set_buffers, 4u);  // 480 rows, 128 a strip
  EXPECT_GT(device_stats().lz4_strips, 0u);
  // Damage: one changed pixel in blue only travels as one pixel.
  LevelFrame next = frame;
  next.at(700, 400, 2) ^= 1;
  const uint64_t before = device_stats().bulk_bytes;
  ASSERT_TRUE(transport->push(next, {700, 400, 1, 1}).ok());
  EXPECT_EQ(on_screen(), next);
  EXPECT_EQ(device_stats().bulk_bytes - before, 4u);
}

TEST_F(GudUmockdev, Rgb565DisplayOnAnXrgb8888OnlyDeviceArrivesExactlyInWiderFields) {
  GudDisplayConfig c;
  c.spec = find_display_preset("rgb565-320x240");
  c.formats = {gud::kFormatXrgb8888};
  plug(c);
  const LevelFrame frame = testing::colour_test_pattern(320, 240, {32, 64, 32}, 8);
  ASSERT_TRUE(transport->push(frame, full(frame)).ok());
  EXPECT_EQ(transport->format(), gud::kFormatXrgb8888);
  EXPECT_EQ(on_screen(), frame);
}

TEST_F(GudUmockdev, ColourDisplayOnADeviceWithoutAWideEnoughFormatIsANamedError) {
  GudDisplayConfig c;
  c.spec = find_display_preset("rgb565-320x240");
  c.formats = {gud::kFormatRgb332, gud::kFormatR8};
  plug(c);
  const Status s = transport->connect();
  EXPECT_EQ(s.code, ErrorCode::kUnsupported);
  EXPECT_NE(s.detail.find("the device offers RGB332, R8; colour display 'rgb565-320x240' with 32/64/32 levels"),
            std::string::npos) << s.detail;
}

TEST_F(GudUmockdev, AGreyFrameForAColourDisplayIsRefusedNamingTheChannels) {
  plug(find_display_preset("rgb565-320x240"));
  const LevelFrame grey = testing::test_pattern(320, 240, 32);
  const Status g = transport->push(grey, full(grey));
  EXPECT_EQ(g.code, ErrorCode::kInvalidInput);
  EXPECT_NE(g.detail.find("frame has 1 channel(s) but usb:1d50:614d takes 3 (r, g, b)"), std::string::npos) << g.detail;
}

TEST_F(GudUmockdev, ADeviceOfferingOnlyColourDescribesAColourDisplay) {
  GudDisplayConfig c;
  c.spec = find_display_preset("rgb565-320x240");
  plug(c);
  GudTransportOptions o;  // no display given: the device's formats say what it is
  o.timeouts = {300, 300};
  transport = std::make_unique<GudTransport>(libusb_opener({gud::kDefaultIds[0], gud::kDefaultIds[1]}), o);
  ASSERT_TRUE(transport->connect().ok());
  const DisplaySpec& d = transport->display();
  ASSERT_TRUE(d.is_colour());
  EXPECT_EQ(d.components[1].levels.levels(), 64);
  EXPECT_EQ(transport->format(), gud::kFormatRgb565);
  const LevelFrame frame = testing::colour_test_pattern(320, 240, {32, 64, 32}, 2);
  ASSERT_TRUE(transport->push(frame, full(frame)).ok());
  EXPECT_EQ(on_screen(), frame);
}

TEST_F(GudUmockdev, OnlyDamageTravelsAndUnchangedFramesSendNothing) {
  plug(testing::paper_800x480());
  LevelFrame frame = testing::test_pattern(800, 480, 2, 5);
  ASSERT_TRUE(transport->push(frame, full(frame)).ok());
  const uint64_t bulk0 = bridge.counters(node).bulk_out_bytes;
  const uint64_t urbs0 = bridge.counters(node).submitted;
  EXPECT_EQ(bulk0, 48000u);
  frame.at(401, 200) ^= 1;
  ASSERT_TRUE(transport->push(frame, {401, 200, 1, 1}).ok());
  EXPECT_EQ(bridge.counters(node).bulk_out_bytes - bulk0, 1u);  // one R1 byte
  EXPECT_EQ(on_screen(), frame);
  const uint64_t urbs1 = bridge.counters(node).submitted;
  EXPECT_GT(urbs1, urbs0);
  ASSERT_TRUE(transport->push(frame, Rect{}).ok());
  EXPECT_EQ(bridge.counters(node).submitted, urbs1);  // not a single URB
}

TEST_F(GudUmockdev, KernelDriverBoundToTheInterfaceIsDetached) {
  GudDisplayConfig c;
  c.spec = testing::oled_128x64();
  plug(c, {.kernel_driver = "gud"});
  EXPECT_EQ(bridge.kernel_driver(node), "gud");
  ASSERT_TRUE(transport->connect().ok());
  EXPECT_EQ(bridge.kernel_driver(node), "");
}

// ---- faults ---------------------------------------------------------------------------------

TEST_F(GudUmockdev, StallWithStatusOkIsRetriedOnce) {
  plug(testing::oled_128x64());
  ASSERT_TRUE(transport->connect().ok());
  add_fault(Fault::on_control(Kind::kStall, gud::kReqSetBuffer));
  const LevelFrame frame = testing::test_pattern(128, 64, 2, 1);
  ASSERT_TRUE(transport->push(frame, full(frame)).ok());
  EXPECT_EQ(transport->stats().retries, 1u);
  EXPECT_EQ(on_screen(), frame);
}

TEST_F(GudUmockdev, PersistentStallIsANamedPipeError) {
  plug(testing::oled_128x64());
  ASSERT_TRUE(transport->connect().ok());
  add_fault(Fault::on_control(Kind::kStall, gud::kReqSetBuffer).times(-1));
  const LevelFrame frame = testing::test_pattern(128, 64, 2, 1);
  const Status s = transport->push(frame, full(frame));
  EXPECT_EQ(s.code, ErrorCode::kPipe) << s.to_string();
  EXPECT_NE(s.detail.find("SET_BUFFER"), std::string::npos) << s.detail;
}

TEST_F(GudUmockdev, BusyStatusAfterStallIsNamedThenRecovers) {
  plug(testing::oled_128x64());
  ASSERT_TRUE(transport->connect().ok());
  {
    std::lock_guard lock(bridge.device_mutex());
    gud->display().fail_next(gud::kReqSetBuffer, gud::kStatusBusy, 2);
  }
  const LevelFrame frame = testing::test_pattern(128, 64, 2, 8);
  const Status s = transport->push(frame, full(frame));
  EXPECT_EQ(s.code, ErrorCode::kBusy) << s.to_string();
  EXPECT_NE(s.detail.find("GUD_STATUS_BUSY"), std::string::npos);
  ASSERT_TRUE(transport->push(frame, Rect{}).ok());  // the kept damage goes out
  EXPECT_EQ(on_screen(), frame);
}

TEST_F(GudUmockdev, BulkTimeoutIsNamedAndTheNextPushRecovers) {
  plug(testing::oled_128x64());
  ASSERT_TRUE(transport->connect().ok());
  add_fault(Fault::on_bulk(Kind::kNoResponse).times(2));  // the push and its retry
  const LevelFrame frame = testing::test_pattern(128, 64, 2, 4);
  const auto start = std::chrono::steady_clock::now();
  const Status s = transport->push(frame, full(frame));
  EXPECT_EQ(s.code, ErrorCode::kTimeout) << s.to_string();
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(3));
  EXPECT_EQ(bridge.counters(node).discarded, 2u);  // libusb cancelled both URBs
  ASSERT_TRUE(transport->push(frame, Rect{}).ok());
  EXPECT_EQ(on_screen(), frame);
}

TEST_F(GudUmockdev, ControlTimeoutDuringProbeIsNamed) {
  plug(testing::oled_128x64());
  add_fault(Fault::on_control(Kind::kNoResponse, gud::kReqGetFormats));
  const Status s = transport->connect();
  EXPECT_EQ(s.code, ErrorCode::kTimeout) << s.to_string();
}

TEST_F(GudUmockdev, DisconnectMidFrameThenReplugReplaysTheLatestFrame) {
  GudDisplayConfig c;
  c.spec = testing::paper_800x480();
  c.max_buffer_size = 100 * 60;  // eight strips
  plug(c);
  LevelFrame a = testing::test_pattern(800, 480, 2, 1);
  ASSERT_TRUE(transport->push(a, full(a)).ok());
  const LevelFrame b = testing::test_pattern(800, 480, 2, 2);
  add_fault(Fault::on_bulk(Kind::kDisconnect).after(3));  // during the 4th strip
  Status s = transport->push(b, full(b));
  EXPECT_EQ(s.code, ErrorCode::kNoDevice) << s.to_string();
  EXPECT_FALSE(bridge.plugged(node));
  EXPECT_NE(on_screen(), b);  // half old, half new

  // Re-plug: same device, powered up again, at a new bus address.
  {
    std::lock_guard lock(bridge.device_mutex());
    gud->display().reset();
  }
  const std::string node2 = bridge.plug(gud);
  EXPECT_NE(node2, node);
  s = transport->push(b, Rect{});
  ASSERT_TRUE(s.ok()) << s.to_string();
  EXPECT_EQ(transport->stats().reconnects, 1u);
  EXPECT_EQ(transport->stats().replays, 1u);
  EXPECT_EQ(on_screen(), b);
}

TEST_F(GudUmockdev, ShortBulkTransferIsANamedErrorAndIsRetried) {
  plug(testing::oled_128x64());
  ASSERT_TRUE(transport->connect().ok());
  add_fault(Fault::on_bulk(Kind::kShort).times(2).length_of(100));
  const LevelFrame frame = testing::test_pattern(128, 64, 2, 6);
  Status s = transport->push(frame, full(frame));
  EXPECT_EQ(s.code, ErrorCode::kIo) << s.to_string();
  EXPECT_NE(s.detail.find("took 100 of 1024"), std::string::npos) << s.detail;
  ASSERT_TRUE(transport->push(frame, Rect{}).ok());
  EXPECT_EQ(on_screen(), frame);
}

// ---- hostile device: malformed and oversized descriptors and replies --------------------------

TEST_F(GudUmockdev, TruncatedDisplayDescriptorIsRejected) {
  plug(testing::oled_128x64());
  add_fault(Fault::on_control(Kind::kShort, gud::kReqGetDescriptor).times(-1).length_of(20));
  const Status s = transport->connect();
  EXPECT_EQ(s.code, ErrorCode::kProtocol) << s.to_string();
  EXPECT_NE(s.detail.find("20 bytes, expected 30"), std::string::npos) << s.detail;
}

TEST_F(GudUmockdev, WrongMagicMeansNotAGudDisplay) {
  gud::DisplayDescriptor d;
  d.magic = 0xdeadbeef;
  d.max_width = d.min_width = 128;
  d.max_height = d.min_height = 64;
  const Status s = connect_with_descriptor(d);
  EXPECT_EQ(s.code, ErrorCode::kNotFound) << s.to_string();
  EXPECT_NE(s.detail.find("0xdeadbeef"), std::string::npos);
}

TEST_F(GudUmockdev, FutureProtocolVersionIsUnsupported) {
  gud::DisplayDescriptor d;
  d.version = 2;
  d.max_width = d.min_width = 128;
  d.max_height = d.min_height = 64;
  EXPECT_EQ(connect_with_descriptor(d).code, ErrorCode::kUnsupported);
}

TEST_F(GudUmockdev, EmptySizeRangeIsRejected) {
  gud::DisplayDescriptor d;
  d.min_width = 200;
  d.max_width = 128;
  d.max_height = d.min_height = 64;
  EXPECT_EQ(connect_with_descriptor(d).code, ErrorCode::kProtocol);
  gud::DisplayDescriptor zero;
  EXPECT_EQ(connect_with_descriptor(zero).code, ErrorCode::kProtocol);
}

TEST_F(GudUmockdev, FullUpdateWithCompressionIsRejected) {
  gud::DisplayDescriptor d;
  d.flags = gud::kDisplayFlagFullUpdate;
  d.compression = gud::kCompressionLz4;
  d.max_width = d.min_width = 128;
  d.max_height = d.min_height = 64;
  EXPECT_EQ(connect_with_descriptor(d).code, ErrorCode::kProtocol);
}

TEST_F(GudUmockdev, HugeMaxBufferSizeIsCappedNotAllocated) {
  gud::DisplayDescriptor d;
  d.max_buffer_size = 0xffffffffu;
  d.max_width = d.min_width = 128;
  d.max_height = d.min_height = 64;
  ASSERT_TRUE(connect_with_descriptor(d).ok());
  EXPECT_EQ(transport->info().buffer_size, gud::kMaxBufferSizeCap);
  const LevelFrame frame = testing::test_pattern(128, 64, 2, 1);
  // The device itself advertises a smaller buffer internally, so the frame still lands.
  ASSERT_TRUE(transport->push(frame, full(frame)).ok());
  EXPECT_EQ(on_screen(), frame);
}

TEST_F(GudUmockdev, OversizedFormatsReplyIsCutToWhatWasAsked) {
  plug(testing::oled_128x64());
  std::vector<uint8_t> formats(4096, 0x77);  // undefined codes, far past wLength 32
  formats[0] = gud::kFormatR1;
  add_fault(Fault::on_control(Kind::kReplaceReply, gud::kReqGetFormats).times(-1).replying(formats));
  ASSERT_TRUE(transport->connect().ok());
  EXPECT_EQ(transport->info().formats, std::vector<uint8_t>{gud::kFormatR1});
  EXPECT_EQ(transport->info().unknown_formats.size(), 31u);
}

TEST_F(GudUmockdev, NoUsableFormatIsRejected) {
  plug(testing::oled_128x64());
  add_fault(Fault::on_control(Kind::kReplaceReply, gud::kReqGetFormats).times(-1).replying({0x02, 0x04}));
  const Status s = transport->connect();
  EXPECT_EQ(s.code, ErrorCode::kProtocol);
  EXPECT_NE(s.detail.find("no pixel format"), std::string::npos);
}

TEST_F(GudUmockdev, PropertiesReplyOfPartialEntriesIsRejected) {
  plug(testing::oled_128x64());
  add_fault(Fault::on_control(Kind::kReplaceReply, gud::kReqGetProperties).times(-1).replying(std::vector<uint8_t>(15, 1)));
  const Status s = transport->connect();
  EXPECT_EQ(s.code, ErrorCode::kProtocol);
  EXPECT_NE(s.detail.find("not a multiple of 10"), std::string::npos);
}

TEST_F(GudUmockdev, NoConnectorsIsRejected) {
  plug(testing::oled_128x64());
  add_fault(Fault::on_control(Kind::kShort, gud::kReqGetConnectors).times(-1).length_of(0));
  EXPECT_EQ(transport->connect().code, ErrorCode::kProtocol);
}

TEST_F(GudUmockdev, ModesOutsideTheDescriptorRangeAreDroppedAndNoneLeftIsRejected) {
  plug(testing::oled_128x64());
  add_fault(Fault::on_control(Kind::kReplaceReply, gud::kReqGetConnectorModes).times(-1).replying(gud::serialize(gud::DisplayMode::native(60000, 60000))));
  const Status s = transport->connect();
  EXPECT_EQ(s.code, ErrorCode::kProtocol);
  EXPECT_NE(s.detail.find("none inside"), std::string::npos) << s.detail;
}

TEST_F(GudUmockdev, ModesReplyOfPartialEntriesIsRejected) {
  plug(testing::oled_128x64());
  add_fault(Fault::on_control(Kind::kReplaceReply, gud::kReqGetConnectorModes).times(-1).replying(std::vector<uint8_t>(25, 0)));
  EXPECT_EQ(transport->connect().code, ErrorCode::kProtocol);
}

TEST_F(GudUmockdev, UndefinedStatusValueIsAProtocolError) {
  plug(testing::oled_128x64());
  ASSERT_TRUE(transport->connect().ok());
  add_fault(Fault::on_control(Kind::kStall, gud::kReqSetBuffer).times(-1));
  add_fault(Fault::on_control(Kind::kReplaceReply, gud::kReqGetStatus).times(-1).replying({0x2a}));
  const LevelFrame frame = testing::test_pattern(128, 64, 2, 1);
  const Status s = transport->push(frame, full(frame));
  EXPECT_EQ(s.code, ErrorCode::kProtocol) << s.to_string();
  EXPECT_NE(s.detail.find("not defined by GUD"), std::string::npos);
}

TEST_F(GudUmockdev, EmptyConnectorStatusReplyIsRejected) {
  plug(testing::oled_128x64());
  add_fault(Fault::on_control(Kind::kShort, gud::kReqGetConnectorStatus).times(-1).length_of(0));
  EXPECT_EQ(transport->connect().code, ErrorCode::kProtocol);
}

TEST_F(GudUmockdev, DeviceOutsideTheVidPidListIsNotTouched) {
  GudDisplayConfig c;
  c.spec = testing::oled_128x64();
  c.vendor_id = 0x1209;
  c.product_id = 0x0001;
  plug(c);
  const Status s = transport->connect();
  EXPECT_EQ(s.code, ErrorCode::kNotFound) << s.to_string();
  EXPECT_EQ(bridge.counters(node).control, 0u);
  // Named explicitly, it is found by its vendor interface and magic.
  GudTransportOptions o;
  o.timeouts = {300, 300};
  GudTransport explicit_id(libusb_opener({{0x1209, 0x0001}}), o);
  ASSERT_TRUE(explicit_id.connect().ok());
  EXPECT_EQ(explicit_id.name(), "usb:1209:0001");
}

// ---- users' pain point: permissions ----------------------------------------------------------

TEST_F(GudUmockdev, PermissionDeniedExplainsTheUdevRule) {
  plug(testing::oled_128x64());
  // As an unprivileged user the node is unreadable (root would bypass the mode bits, so
  // the check runs in a child that drops to 'nobody').
  namespace fs = std::filesystem;
  const fs::path root = bridge.root_dir();
  // Everything of the testbed becomes usable by anyone (sysfs, the ioctl sockets, and the
  // directories where the emulated udev netlink socket is bound), except the device node,
  // which gets the root-only 0600 a system without phosphor's udev rule gives it.
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (!e.is_symlink()) ::chmod(e.path().c_str(), e.is_directory() ? 0777 : 0666);
  }
  ::chmod(root.c_str(), 0777);
  ASSERT_EQ(::chmod((root / "dev/bus/usb/001/002").c_str(), 0600), 0);
  int pipefd[2];
  ASSERT_EQ(::pipe(pipefd), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::close(pipefd[0]);
    if (::setgid(65534) != 0 || ::setuid(65534) != 0) ::_exit(3);
    GudTransportOptions o;
    o.timeouts = {300, 300};
    GudTransport t(libusb_opener({gud::kDefaultIds[0]}), o);
    const Status s = t.connect();
    const std::string text = s.to_string();
    if (::write(pipefd[1], text.data(), text.size()) < 0) ::_exit(4);
    ::_exit(s.code == ErrorCode::kAccess ? 0 : 1);
  }
  ::close(pipefd[1]);
  std::string text;
  char buf[512];
  for (ssize_t n; (n = ::read(pipefd[0], buf, sizeof buf)) > 0;) text.append(buf, static_cast<size_t>(n));
  ::close(pipefd[0]);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << text;
  EXPECT_NE(text.find("PHOSPHOR_ERROR_ACCESS"), std::string::npos) << text;
  EXPECT_NE(text.find("udev/70-phosphor.rules"), std::string::npos) << text;
  EXPECT_NE(text.find("uaccess"), std::string::npos) << text;
}

}  // namespace
}  // namespace phosphor::usb
