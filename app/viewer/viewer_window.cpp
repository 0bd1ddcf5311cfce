#include "app/io/scene_source.hpp"
#include "app/viewer/viewer.hpp"

#include <SDL.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "app/cli/args.hpp"
#include "app/cli/frame_count.hpp"
#include "app/cli/output_path.hpp"
#include "app/io/png.hpp"
#include "app/viewer/view_args.hpp"

namespace kinviz {

namespace {

struct SdlWindow {
  SDL_Window* window = nullptr;
  SdlWindow(const std::string& title, int w, int h) {
    // The window surface must be plain X11 memory: SDL's default GL-accelerated surface would
    // load the window system's GL next to the offscreen one (and crashes with OSMesa).
    SDL_SetHint(SDL_HINT_FRAMEBUFFER_ACCELERATION, "0");
    if (SDL_Init(SDL_INIT_VIDEO) != 0)
      throw std::runtime_error(std::string("view: cannot open a window: ") + SDL_GetError() +
                               " (no display? run it under Xvfb, see docs/viewer.md)");
    window = SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, w, h,
                              SDL_WINDOW_RESIZABLE);
    if (!window) {
      const std::string why = SDL_GetError();
      SDL_Quit();
      throw std::runtime_error("view: cannot create the window: " + why);
    }
  }
  ~SdlWindow() {
    SDL_DestroyWindow(window);
    SDL_Quit();
  }
  // Copies the finished frame into the window.
  void show(const render::Image& image) {
    SDL_Surface* target = SDL_GetWindowSurface(window);
    if (!target)
      throw std::runtime_error(std::string("view: no window surface: ") + SDL_GetError());
    SDL_Surface* src = SDL_CreateRGBSurfaceWithFormatFrom(
        const_cast<std::uint8_t*>(image.rgba.data()), image.width, image.height, 32,
        image.width * 4, SDL_PIXELFORMAT_RGBA32);
    if (!src)
      throw std::runtime_error(std::string("view: cannot wrap the frame: ") + SDL_GetError());
    SDL_SetSurfaceBlendMode(src, SDL_BLENDMODE_NONE);
    SDL_BlitSurface(src, nullptr, target, nullptr);
    SDL_FreeSurface(src);
    SDL_UpdateWindowSurface(window);
  }
};

// The ImGuiKey_ of a window key the panel's text fields use, or -1.
int imguiKey(SDL_Keycode k) {
  switch (k) {
    case SDLK_TAB:
      return ImGuiKey_Tab;
    case SDLK_LEFT:
      return ImGuiKey_LeftArrow;
    case SDLK_RIGHT:
      return ImGuiKey_RightArrow;
    case SDLK_UP:
      return ImGuiKey_UpArrow;
    case SDLK_DOWN:
      return ImGuiKey_DownArrow;
    case SDLK_HOME:
      return ImGuiKey_Home;
    case SDLK_END:
      return ImGuiKey_End;
    case SDLK_DELETE:
      return ImGuiKey_Delete;
    case SDLK_BACKSPACE:
      return ImGuiKey_Backspace;
    case SDLK_RETURN:
      return ImGuiKey_Enter;
    case SDLK_KP_ENTER:
      return ImGuiKey_KeyPadEnter;
    case SDLK_ESCAPE:
      return ImGuiKey_Escape;
    default:
      return -1;
  }
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
  if (!f) throw std::runtime_error("view: cannot write " + path);
}

}  // namespace

int runView(const std::vector<std::string>& words) {
  Args args(
      "kinviz view SCENE [--size WxH] [--time T] [--play] [--theme light|dark] [--projection P] "
      "[--set NAME=VALUE] [--plot Q1,Q2 [--plot-under]] [--screenshot FILE.png] [--state FILE] "
      "[--exit-after-frames N]");
  args.option("size", "window size WxH in pixels (default 1100x680)")
      .option("time", "initial time (default: the scene's start)")
      .flag("play", "start playing")
      .option("set", "override a parameter or a coordinate's motion: NAME=VALUE", true)
      .option("o", "folder for saved figures and sequences (default out/SCENE)")
      .option("screenshot", "write the last frame to this PNG file on exit")
      .option("state", "write the viewer state (key=value lines) to this file on exit")
      .option("duration", "seconds of motion the Render sequence button renders (default: all)")
      .option("exit-after-frames", "quit after N frames (scripts and tests)");
  declareStyleOptions(args);
  declareViewOptions(args);
  declarePlotPanelOptions(args);
  addPackagePathOption(args);
  try {
    args.parse(words);
    usePackagePaths(args);
    if (args.helpRequested()) {
      std::cout << args.help()
                << "Opens an interactive window. Mouse: left-drag orbit, right/middle-drag pan, "
                   "wheel zoom;\nin the plot panel (--plot, or the Plot tab) a click or drag sets "
                   "the time.\n"
                   "Keys: space play/pause, Home reset view, q or Esc quit.\n";
      return 0;
    }
    if (args.positional().size() != 1) throw UsageError("view needs exactly one SCENE");
    ViewerOptions vo;
    vo.scene = args.positional()[0];
    vo.sets = args.all("set");
    if (const auto size = args.get("size"))
      std::tie(vo.width, vo.height) = parseSize(*size, "size");
    applyStyleOptions(args, vo.view, vo.renderer);
    applyViewOptions(args, vo.view);
    vo.start_time = args.number("time");
    vo.playing = args.has("play");
    vo.out_dir = args.get("o").value_or("");
    if (args.has("o")) checkOutputFolder(vo.out_dir, "o");
    vo.sequence_duration = args.number("duration", 0.0, kMaxDuration, true).value_or(0);
    const PlotPanelRequest plot = plotPanelRequest(args);
    vo.plot = plot.y;
    vo.plot_under = plot.placement == render::PlotPlacement::Under;
    const std::optional<int> exit_after = args.integer("exit-after-frames");
    if (exit_after && *exit_after < 1)
      throw UsageError("option --exit-after-frames: " + std::to_string(*exit_after) +
                       " is out of range, expected at least 1");

    ViewerCore core(vo);
    // SDL turns SIGINT and SIGTERM into a quit event (a clean exit that removes temporaries)
    // only when they have their default action: hand them back from app/temp_cleanup.
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    SdlWindow window("kinviz view " + core.scene().name, vo.width, vo.height);
    bool running = true;
    auto last = std::chrono::steady_clock::now();
    while (running) {
      SDL_Event e;
      while (SDL_PollEvent(&e)) {
        switch (e.type) {
          case SDL_QUIT:
            running = false;
            break;
          case SDL_TEXTINPUT:
            core.textInput(e.text.text);
            break;
          case SDL_KEYUP:
            if (const int k = imguiKey(e.key.keysym.sym); k >= 0) core.key(k, false);
            break;
          case SDL_KEYDOWN:
            if (const int k = imguiKey(e.key.keysym.sym); k >= 0) core.key(k, true);
            // While a text field has the keyboard the keys type (Esc leaves the field).
            if (core.wantsTextInput()) break;
            if (e.key.keysym.sym == SDLK_q || e.key.keysym.sym == SDLK_ESCAPE) running = false;
            if (e.key.keysym.sym == SDLK_SPACE) core.state().playing = !core.state().playing;
            if (e.key.keysym.sym == SDLK_HOME) {
              resetView(core.state());
              core.resize(vo.width, vo.height);  // applies the view options
            }
            break;
          case SDL_MOUSEMOTION:
            core.mouseMove(float(e.motion.x), float(e.motion.y));
            break;
          case SDL_MOUSEBUTTONDOWN:
          case SDL_MOUSEBUTTONUP: {
            const int b = e.button.button == SDL_BUTTON_LEFT     ? 0
                          : e.button.button == SDL_BUTTON_RIGHT  ? 1
                          : e.button.button == SDL_BUTTON_MIDDLE ? 2
                                                                 : -1;
            core.mouseMove(float(e.button.x), float(e.button.y));
            if (b >= 0) core.mouseButton(b, e.type == SDL_MOUSEBUTTONDOWN);
            break;
          }
          case SDL_MOUSEWHEEL:
            core.mouseWheel(float(e.wheel.y));
            break;
          case SDL_WINDOWEVENT:
            if (e.window.event == SDL_WINDOWEVENT_SIZE_CHANGED) {
              vo.width = std::max(16, e.window.data1);
              vo.height = std::max(16, e.window.data2);
              core.resize(vo.width, vo.height);
            }
            break;
          default:
            break;
        }
      }
      const auto now = std::chrono::steady_clock::now();
      const double dt = std::chrono::duration<double>(now - last).count();
      last = now;
      window.show(core.frame(dt));
      if (exit_after && core.frameCount() >= *exit_after) running = false;
      // About 60 frames per second at most.
      const double spent =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - now).count();
      if (spent < 1.0 / 60.0) SDL_Delay(Uint32((1.0 / 60.0 - spent) * 1000.0));
    }
    if (const auto shot = args.get("screenshot")) {
      writePng(*shot, core.image());
      std::printf("kinviz: wrote %s (%dx%d)\n", shot->c_str(), core.image().width,
                  core.image().height);
    }
    if (const auto state = args.get("state")) writeText(*state, core.stateDump());
    return 0;
  } catch (const UsageError& e) {
    std::cerr << args.usageErrorLine(e.what()) << "\n";
    return 2;
  } catch (const SceneError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "kinviz: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace kinviz
