// The window: GLFW (GL 4.5 core), the framework FBO blitted to the screen, the ImGui panel over it,
// the mouse orbiting the camera, and the step switcher keeping each step's values while you switch.
#include <cstdio>

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include "common/app/cli.h"
#include "common/assets/assets.h"
#include "common/app/headless.h"
#include "common/gl/context.h"
#include "common/gl/gl.h"
#include "common/ui/panel.h"

namespace cglab {

namespace {

struct Session {  // every step of the chapter, each with its own parameter values
  std::vector<std::unique_ptr<Step>> steps;
  std::vector<ParamSet> params;
  std::vector<StepInfo> infos;
  double scroll = 0;
};

// The CJK UI font (asset cjk_font) with just the glyphs the steps' texts use, so the atlas stays small.
// Without the asset the panel falls back to ImGui's own font and says why on stderr.
ImVector<ImWchar> loadUiFont(const Session& s) {
  ImVector<ImWchar> ranges;
  std::string file;
  try {
    file = resolveInput("cjk_font", "cjk_font");
  } catch (const InputError& e) {
    std::fprintf(stderr, "cglab: %s; the panel shows Chinese as '?'\n", e.what());
    return ranges;
  }
  ImFontGlyphRangesBuilder builder;
  builder.AddRanges(ImGui::GetIO().Fonts->GetGlyphRangesDefault());
  for (size_t k = 0; k < s.steps.size(); ++k) {
    builder.AddText(s.infos[k].title.c_str());
    for (const auto& d : s.params[k].decls()) builder.AddText(d.doc.c_str());
  }
  builder.BuildRanges(&ranges);
  ImGui::GetIO().Fonts->AddFontFromFileTTF(file.c_str(), 16.0f, nullptr, ranges.Data);
  return ranges;  // must outlive the font atlas build
}

void onScroll(GLFWwindow* w, double, double dy) { static_cast<Session*>(glfwGetWindowUserPointer(w))->scroll += dy; }

void screenshot(const std::string& path, int w, int h) {
  std::vector<unsigned char> raw(size_t(w) * h * 3), img(raw.size());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, raw.data());
  const size_t row = size_t(w) * 3;
  for (int y = 0; y < h; ++y) std::copy_n(&raw[size_t(y) * row], row, &img[size_t(h - 1 - y) * row]);
  writePng(path, w, h, 3, img, {{"Software", std::string("CG Lab ") + CGLAB_VERSION}});
}

}  // namespace

int runWindow(const std::string& stepName, const std::vector<std::string>& sets, int frames,
              const std::string& shot) {
  Session s;
  int current = 0;
  for (const auto& f : steps()) {
    s.steps.push_back(f());
    s.params.emplace_back(s.steps.back()->params());
    s.infos.push_back(s.steps.back()->info());
  }
  if (!stepName.empty()) {
    const std::string id = makeStep(stepName)->info().id;  // InputError for an unknown step
    for (size_t k = 0; k < s.infos.size(); ++k)
      if (s.infos[k].id == id) current = int(k);
    for (const auto& a : sets) s.params[size_t(current)].set(a);
  }
  if (!glfwInit())
    throw InputError("no display for a window (set DISPLAY, or run under xvfb-run); headless: cglab render");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, GLFW_TRUE);
  GLFWwindow* win = glfwCreateWindow(1280, 720, "CG Lab", nullptr, nullptr);
  if (!win) {
    glfwTerminate();
    throw std::runtime_error("GLFW could not open an OpenGL 4.5 core window");
  }
  glfwMakeContextCurrent(win);
  glfwSwapInterval(frames > 0 ? 0 : 1);
  gladLoadGL(reinterpret_cast<GLADloadfunc>(glfwGetProcAddress));
  gl::installDebugOutput();
  glfwSetWindowUserPointer(win, &s);
  glfwSetScrollCallback(win, onScroll);  // before ImGui, which chains to it

  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini litter in the user's folder
  ImVector<ImWchar> glyphs = loadUiFont(s);
  ImGui_ImplGlfw_InitForOpenGL(win, true);
  ImGui_ImplOpenGL3_Init("#version 450");
  {
    Renderer renderer;
    renderer.setLateCounters(true);  // the panel shows the previous frame's counts; the loop never waits
    Panel panel;
    int fbw = 0, fbh = 0;
    glfwGetFramebufferSize(win, &fbw, &fbh);
    gl::Framebuffer fb(1, 1);
    double lastX = 0, lastY = 0;
    glfwGetCursorPos(win, &lastX, &lastY);
    for (int frame = 1; !glfwWindowShouldClose(win); ++frame) {
      glfwPollEvents();
      glfwGetFramebufferSize(win, &fbw, &fbh);
      const int viewW = fbw - int(Panel::kWidth);  // the scene left of the panel, same pixels as headless
      if (viewW < 1 || fbh < 1) continue;          // minimised or too narrow
      fb.resize(viewW, fbh);
      Step& step = *s.steps[size_t(current)];
      ParamSet& p = s.params[size_t(current)];

      // the mouse orbits the camera where the panel does not want it
      double x, y;
      glfwGetCursorPos(win, &x, &y);
      const ImGuiIO& io = ImGui::GetIO();
      if (!io.WantCaptureMouse && glfwGetMouseButton(win, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS)
        orbitDrag(p, x - lastX, y - lastY);
      if (!io.WantCaptureMouse && s.scroll != 0) orbitZoom(p, s.scroll);
      s.scroll = 0, lastX = x, lastY = y;
      if (panel.playing() && p.has("time")) {  // real time, wrapped to the parameter's range
        const ParamDecl& t = p.decl("time");
        double& time = p.edit("time")[0];
        time += io.DeltaTime;
        if (time > t.max) time = t.min;
      }

      FrameStats stats;
      std::string inputError;
      try {
        stats = renderer.drawFrame(step, p, fb);
      } catch (const InputError& e) {  // a corrupt image typed in the panel, say: shown at its top, not fatal
        inputError = e.what();
      }
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      glViewport(0, 0, fbw, fbh);
      glClearColor(0, 0, 0, 1);
      glClear(GL_COLOR_BUFFER_BIT);
      glBlitNamedFramebuffer(fb.id(), 0, 0, 0, viewW, fbh, 0, 0, viewW, fbh, GL_COLOR_BUFFER_BIT, GL_NEAREST);

      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      panel.draw(s.infos, current, p, stats, step.notes(p, stats.counters), inputError);
      ImGui::Render();
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      glfwSetWindowTitle(win, ("CG Lab  " + s.infos[size_t(current)].id + "  " + s.infos[size_t(current)].title).c_str());
      if (frames > 0 && frame >= frames) {
        if (!shot.empty()) screenshot(shot, fbw, fbh);
        break;
      }
      glfwSwapBuffers(win);
    }
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(win);
  glfwTerminate();
  if (!shot.empty()) std::printf("wrote %s\n", shot.c_str());
  return 0;
}

}  // namespace cglab
