// The speed baseline of `cglab bench speed`: step 10.1's default scene drawn the way the textbook's own
// programs draw it, sharing no code with CG Lab (only the glad loader, GLFW, EGL and GLM): the textbook's
// torus (inner 0.5, outer 0.2, prec 48), the lecture's procedural-bump shaders with the textbook's gold
// material and light, back faces culled, uniforms set once, one VAO, a frame = clear + one glDrawElements
// + glFinish.
//   headless: a non-debug EGL surfaceless context, an FBO of RGBA8 colour and 24-bit depth renderbuffers
//   window:   a GLFW window with its default framebuffer and swap interval 0, presentation included
// Usage: cglab-bare-loop headless|window [WxH] [FRAMES]; prints `ms/frame median p90: M P` on stdout.
#include <glad/egl.h>
#include <glad/gl.h>
#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace {

const char* kVertex = R"(#version 430
layout (location=0) in vec3 vertPos;
layout (location=1) in vec3 vertNormal;
out vec3 varyingNormal, varyingLightDir, varyingVertPos, originalVertex;
uniform vec3 lightPos;
uniform mat4 mv_matrix, proj_matrix, norm_matrix;
void main(void)
{   varyingVertPos = (mv_matrix * vec4(vertPos,1.0)).xyz;
    varyingLightDir = lightPos - varyingVertPos;
    varyingNormal = (norm_matrix * vec4(vertNormal,1.0)).xyz;
    originalVertex = vertPos;
    gl_Position = proj_matrix * mv_matrix * vec4(vertPos,1.0);
})";

const char* kFragment = R"(#version 430
in vec3 varyingNormal, varyingLightDir, varyingVertPos, originalVertex;
out vec4 fragColor;
uniform vec4 globalAmbient, matAmb, matDif, matSpe;
uniform float matShi;
void main(void)
{   vec3 N;
    float a = 0.25;        // a controls height of bumps
    float b = 100.0;       // b controls width of bumps
    float x = originalVertex.x;
    float y = originalVertex.y;
    float z = originalVertex.z;
    N.x = varyingNormal.x + a*sin(b*x);    // perturb normal using sine
    N.y = varyingNormal.y + a*sin(b*y);
    N.z = varyingNormal.z + a*sin(b*z);
    N = normalize(N);
    vec3 L = normalize(varyingLightDir);
    vec3 V = normalize(-varyingVertPos);
    vec3 H = normalize(L + V);
    float cosTheta = dot(L,N);
    float cosPhi = dot(H,N);
    vec3 ambient = (globalAmbient * matAmb).xyz;
    vec3 diffuse = matDif.xyz * max(cosTheta,0.0);
    vec3 specular = matSpe.xyz * pow(max(cosPhi,0.0), matShi*3.0);
    fragColor = vec4(ambient + diffuse + specular, 1.0);
})";

GLuint compile(GLenum stage, const char* text) {
  GLuint s = glCreateShader(stage);
  glShaderSource(s, 1, &text, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) std::fprintf(stderr, "cglab-bare-loop: shader does not compile\n"), std::exit(1);
  return s;
}

// The textbook's torus: (prec+1)² vertices, two triangles per quad, position and normal interleaved.
GLsizei makeTorus(int prec) {
  std::vector<float> v;
  for (int i = 0; i <= prec; ++i)
    for (int j = 0; j <= prec; ++j) {
      const float ring = 6.2831853f * i / prec, tube = 6.2831853f * j / prec;
      const glm::vec3 radial(std::cos(ring), 0, -std::sin(ring));
      const glm::vec3 n = std::cos(tube) * radial + std::sin(tube) * glm::vec3(0, 1, 0), p = 0.5f * radial + 0.2f * n;
      v.insert(v.end(), {p.x, p.y, p.z, n.x, n.y, n.z});
    }
  std::vector<unsigned> idx;
  for (int i = 0; i < prec; ++i)
    for (int j = 0; j < prec; ++j) {
      const unsigned a = i * (prec + 1) + j, b = a + prec + 1;
      idx.insert(idx.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  GLuint vao, buf[2];
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(2, buf);
  glBindBuffer(GL_ARRAY_BUFFER, buf[0]);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(v.size() * 4), v.data(), GL_STATIC_DRAW);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 24, nullptr);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 24, reinterpret_cast<void*>(12));
  glEnableVertexAttribArray(0);
  glEnableVertexAttribArray(1);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buf[1]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(idx.size() * 4), idx.data(), GL_STATIC_DRAW);
  return GLsizei(idx.size());
}

// The program with step 10.1's default view: camera 2.6 from the origin, 35° up, 45° field of view; the
// textbook's light (5,2,2) and gold material, global ambient 0.7.
void makeProgram(int w, int h) {
  GLuint p = glCreateProgram();
  glAttachShader(p, compile(GL_VERTEX_SHADER, kVertex));
  glAttachShader(p, compile(GL_FRAGMENT_SHADER, kFragment));
  glLinkProgram(p);
  glUseProgram(p);
  const float pitch = glm::radians(35.0f);
  const glm::mat4 view = glm::lookAt(2.6f * glm::vec3(0, std::sin(pitch), std::cos(pitch)), glm::vec3(0), glm::vec3(0, 1, 0));
  const glm::mat4 proj = glm::perspective(glm::radians(45.0f), float(w) / float(h), 0.1f, 1000.0f);
  glUniformMatrix4fv(glGetUniformLocation(p, "mv_matrix"), 1, GL_FALSE, glm::value_ptr(view));
  glUniformMatrix4fv(glGetUniformLocation(p, "proj_matrix"), 1, GL_FALSE, glm::value_ptr(proj));
  glUniformMatrix4fv(glGetUniformLocation(p, "norm_matrix"), 1, GL_FALSE, glm::value_ptr(glm::inverseTranspose(view)));
  glUniform3fv(glGetUniformLocation(p, "lightPos"), 1, glm::value_ptr(glm::vec3(view * glm::vec4(5, 2, 2, 1))));
  glUniform4f(glGetUniformLocation(p, "globalAmbient"), 0.7f, 0.7f, 0.7f, 1);
  glUniform4f(glGetUniformLocation(p, "matAmb"), 0.2473f, 0.1995f, 0.0745f, 1);
  glUniform4f(glGetUniformLocation(p, "matDif"), 0.7516f, 0.6065f, 0.2265f, 1);
  glUniform4f(glGetUniformLocation(p, "matSpe"), 0.6283f, 0.5558f, 0.3661f, 1);
  glUniform1f(glGetUniformLocation(p, "matShi"), 51.2f);
}

void headlessContext() {
  if (!gladLoaderLoadEGL(EGL_NO_DISPLAY)) std::fprintf(stderr, "cglab-bare-loop: no libEGL\n"), std::exit(1);
  EGLDisplay dpy = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  eglInitialize(dpy, nullptr, nullptr);
  gladLoaderLoadEGL(dpy);
  eglBindAPI(EGL_OPENGL_API);
  const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5, EGL_CONTEXT_OPENGL_PROFILE_MASK,
                            EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  EGLContext ctx = eglCreateContext(dpy, EGLConfig(nullptr), EGL_NO_CONTEXT, attribs);
  if (ctx == EGL_NO_CONTEXT || !eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx))
    std::fprintf(stderr, "cglab-bare-loop: no EGL surfaceless GL 4.5 context\n"), std::exit(1);
  gladLoadGL(reinterpret_cast<GLADloadfunc>(eglGetProcAddress));
}

}  // namespace

int main(int argc, char** argv) {
  const bool window = argc > 1 && std::strcmp(argv[1], "window") == 0;
  int w = 1280, h = 720;
  if (argc > 2) std::sscanf(argv[2], "%dx%d", &w, &h);
  const int frames = argc > 3 ? std::atoi(argv[3]) : 100;
  GLFWwindow* win = nullptr;
  if (window) {
    if (!glfwInit()) std::fprintf(stderr, "cglab-bare-loop: no display\n"), std::exit(1);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    win = glfwCreateWindow(w, h, "bare loop", nullptr, nullptr);
    if (!win) std::fprintf(stderr, "cglab-bare-loop: no GL 4.5 window\n"), std::exit(1);
    glfwMakeContextCurrent(win);
    glfwSwapInterval(0);
    gladLoadGL(reinterpret_cast<GLADloadfunc>(glfwGetProcAddress));
  } else {
    headlessContext();
    GLuint fbo, rb[2];
    glGenFramebuffers(1, &fbo);
    glGenRenderbuffers(2, rb);
    glBindRenderbuffer(GL_RENDERBUFFER, rb[0]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glBindRenderbuffer(GL_RENDERBUFFER, rb[1]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[0]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb[1]);
  }
  const GLsizei count = makeTorus(48);
  makeProgram(w, h);
  glViewport(0, 0, w, h);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glEnable(GL_CULL_FACE);  // as the textbook's programs do; the torus is wound counter-clockwise outside
  std::vector<double> ms;
  for (int k = -3; k < frames; ++k) {  // three warm-up frames
    const auto t0 = std::chrono::steady_clock::now();
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, nullptr);
    if (win) glfwSwapBuffers(win), glfwPollEvents();
    glFinish();
    if (k >= 0) ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  std::printf("ms/frame median p90: %.3f %.3f\n", ms[ms.size() / 2], ms[ms.size() * 9 / 10]);
  if (win) glfwDestroyWindow(win), glfwTerminate();
  return 0;
}
