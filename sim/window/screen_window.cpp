#include "sim/window/screen_window.h"

#include <SDL.h>

#include "driver/error.h"

namespace phosphor::sim {

struct ScreenWindow::Impl {
  SDL_Window* window = nullptr;
  SDL_Renderer* renderer = nullptr;
  SDL_Texture* texture = nullptr;
  int width = 0, height = 0;
  bool quit = false;
};

namespace {
[[noreturn]] void sdl_failed(const std::string& what) {
  throw Error(ErrorCode::kUnsupported, what + " failed: " + SDL_GetError() +
                                           "; phosphor view needs a graphical session ($DISPLAY), e.g. run it "
                                           "under xvfb-run");
}
}  // namespace

ScreenWindow::ScreenWindow(const std::string& title, int width, int height) : impl_(std::make_unique<Impl>()) {
  if (width < 1 || height < 1 || width > 16384 || height > 16384) {
    throw Error(ErrorCode::kInvalidInput, "window size " + std::to_string(width) + "x" + std::to_string(height) +
                                              " is outside 1x1..16384x16384");
  }
  if (SDL_InitSubSystem(SDL_INIT_VIDEO) != 0) sdl_failed("SDL video initialisation");
  impl_->width = width;
  impl_->height = height;
  impl_->window = SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_UNDEFINED, SDL_WINDOWPOS_UNDEFINED, width, height, 0);
  if (!impl_->window) {
    SDL_Quit();  // not only the video subsystem: SDL_Quit also closes its D-Bus connection
    sdl_failed("SDL_CreateWindow");
  }
  // The software renderer reads back exactly what it drew, with no GPU needed.
  impl_->renderer = SDL_CreateRenderer(impl_->window, -1, SDL_RENDERER_SOFTWARE);
  if (impl_->renderer) {
    impl_->texture = SDL_CreateTexture(impl_->renderer, SDL_PIXELFORMAT_RGB24, SDL_TEXTUREACCESS_STREAMING, width, height);
  }
  if (!impl_->renderer || !impl_->texture) {
    const std::string err = SDL_GetError();
    if (impl_->renderer) SDL_DestroyRenderer(impl_->renderer);
    SDL_DestroyWindow(impl_->window);
    SDL_Quit();  // not only the video subsystem: SDL_Quit also closes its D-Bus connection
    throw Error(ErrorCode::kUnsupported, "SDL renderer: " + err);
  }
}

ScreenWindow::~ScreenWindow() {
  SDL_DestroyTexture(impl_->texture);
  SDL_DestroyRenderer(impl_->renderer);
  SDL_DestroyWindow(impl_->window);
  SDL_Quit();  // not only the video subsystem: SDL_Quit also closes its D-Bus connection
}

void ScreenWindow::present(const Frame<uint8_t>& rgb) {
  if (rgb.width() != impl_->width || rgb.height() != impl_->height || rgb.channels() != 3) {
    throw Error(ErrorCode::kInternal, "picture does not fit the window");
  }
  SDL_UpdateTexture(impl_->texture, nullptr, rgb.samples().data(), rgb.width() * 3);
  SDL_RenderClear(impl_->renderer);
  SDL_RenderCopy(impl_->renderer, impl_->texture, nullptr, nullptr);
  SDL_RenderPresent(impl_->renderer);
}

bool ScreenWindow::quit_requested() {
  SDL_Event e;
  while (SDL_PollEvent(&e)) {
    if (e.type == SDL_QUIT) impl_->quit = true;
    if (e.type == SDL_KEYDOWN && (e.key.keysym.sym == SDLK_ESCAPE || e.key.keysym.sym == SDLK_q)) impl_->quit = true;
  }
  return impl_->quit;
}

Frame<uint8_t> ScreenWindow::read_back() {
  Frame<uint8_t> out(impl_->width, impl_->height, 3);
  // Re-draw the texture before reading: after SDL_RenderPresent the back buffer's
  // contents are undefined.
  SDL_RenderClear(impl_->renderer);
  SDL_RenderCopy(impl_->renderer, impl_->texture, nullptr, nullptr);
  if (SDL_RenderReadPixels(impl_->renderer, nullptr, SDL_PIXELFORMAT_RGB24, out.samples().data(), impl_->width * 3) != 0) {
    throw Error(ErrorCode::kUnsupported, std::string("SDL_RenderReadPixels: ") + SDL_GetError());
  }
  return out;
}

}  // namespace phosphor::sim
