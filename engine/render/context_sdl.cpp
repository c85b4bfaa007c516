// The SDL2 window: resizable, OpenGL 3.3 core, vsync off until the Display asks for it
// (set_vsync: the frame cap of --max-fps; the task runtime steps by recorded time and drops
// frames rather than simulation steps, so vsync never changes a result). SDL loads libGL itself at run time; GL is
// reached only through SDL_GL_GetProcAddress. The view polls the window's events.
#include <SDL2/SDL.h>

#include <cstdlib>

#include "render/render.hpp"

namespace pourlab::render {

namespace {

class SdlWindowContext final : public Context {
 public:
  SdlWindowContext(const std::string& title, int width, int height) {
    // Without X11 or Wayland, SDL may pick a driver that shows nothing (offscreen, a
    // console); a window nobody sees is a mistake, unless SDL_VIDEODRIVER asks for it.
    auto set = [](const char* v) { const char* s = std::getenv(v); return s != nullptr && *s != '\0'; };
    if (!set("DISPLAY") && !set("WAYLAND_DISPLAY") && !set("SDL_VIDEODRIVER")) {
      throw RenderError("window: no display ($DISPLAY is not set); use --display offscreen");
    }
    if (SDL_Init(SDL_INIT_VIDEO | SDL_INIT_GAMECONTROLLER) != 0) {
      throw RenderError(std::string("window: SDL cannot open a display (") + SDL_GetError() +
                        "); use --display offscreen");
    }
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 3);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
    SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
    SDL_GL_SetAttribute(SDL_GL_DEPTH_SIZE, 0);
    window_ = SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED,
                               width, height,
                               SDL_WINDOW_OPENGL | SDL_WINDOW_RESIZABLE | SDL_WINDOW_SHOWN);
    if (window_ == nullptr) {
      const std::string err = SDL_GetError();
      SDL_Quit();
      throw RenderError("window: cannot create an OpenGL window (" + err + ")");
    }
    context_ = SDL_GL_CreateContext(window_);
    if (context_ == nullptr) {
      const std::string err = SDL_GetError();
      SDL_DestroyWindow(window_);
      SDL_Quit();
      throw RenderError("window: no OpenGL 3.3 core context (" + err + ")");
    }
    SDL_GL_SetSwapInterval(0);
  }
  ~SdlWindowContext() override {
    SDL_GL_DeleteContext(context_);
    SDL_DestroyWindow(window_);
    SDL_Quit();
  }
  std::string name() const override { return "SDL2 window"; }
  bool can_draw() const override { return true; }
  void make_current() override {
    if (SDL_GL_MakeCurrent(window_, context_) != 0) {
      throw RenderError(std::string("window: SDL_GL_MakeCurrent failed: ") + SDL_GetError());
    }
  }
  void* proc(const char* name) const override { return SDL_GL_GetProcAddress(name); }
  void drawable_size(int& width, int& height) const override {
    SDL_GL_GetDrawableSize(window_, &width, &height);
  }
  void swap() override { SDL_GL_SwapWindow(window_); }
  bool set_vsync(bool on) override {
    if (!on) {
      SDL_GL_SetSwapInterval(0);
      return false;
    }
    return SDL_GL_SetSwapInterval(1) == 0 && SDL_GL_GetSwapInterval() == 1;
  }
  int refresh_hz() const override {
    SDL_DisplayMode mode;
    const int index = SDL_GetWindowDisplayIndex(window_);
    if (index < 0 || SDL_GetCurrentDisplayMode(index, &mode) != 0) return 0;
    return mode.refresh_rate;  // 0 when SDL does not know it
  }

 private:
  SDL_Window* window_ = nullptr;
  SDL_GLContext context_ = nullptr;
};

}  // namespace

std::unique_ptr<Context> make_window_context(const std::string& title, int width, int height) {
  return std::make_unique<SdlWindowContext>(title, width, height);
}

}  // namespace pourlab::render
