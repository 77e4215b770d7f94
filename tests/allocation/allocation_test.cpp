// A frame that nothing changed draws without touching the heap (the speed issue: "no per-frame allocation").
// This test binary (its own, so that the render tests keep the sanitizer's allocator) counts every operator new while `counting` is on (around the frames under test only) but
// those the GL driver makes itself: llvmpipe's tessellator, C++ in Mesa, allocates in every patch draw.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <new>

#include <dlfcn.h>

#include "tests/support.h"

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};

bool byTheDriver(void* caller) {
  Dl_info d;
  return dladdr(caller, &d) && d.dli_fname && std::strstr(d.dli_fname, "_dri.so");
}

void* counted(std::size_t n, std::size_t alignment, void* caller) {
  if (counting.load(std::memory_order_relaxed) && !byTheDriver(caller)) allocations.fetch_add(1, std::memory_order_relaxed);
  n = n ? n : 1;
  void* p = alignment > alignof(std::max_align_t) ? std::aligned_alloc(alignment, (n + alignment - 1) / alignment * alignment)
                                                  : std::malloc(n);
  if (!p) throw std::bad_alloc();
  return p;
}
}  // namespace

// Every form, so that nothing of the library's or a sanitizer's own allocator is left to pair with these
// (AddressSanitizer reports a block from its operator new given to free()).
void* operator new(std::size_t n) { return counted(n, 0, __builtin_return_address(0)); }
void* operator new[](std::size_t n) { return counted(n, 0, __builtin_return_address(0)); }
void* operator new(std::size_t n, std::align_val_t a) { return counted(n, std::size_t(a), __builtin_return_address(0)); }
void* operator new[](std::size_t n, std::align_val_t a) { return counted(n, std::size_t(a), __builtin_return_address(0)); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return counted(n, 0, __builtin_return_address(0));
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return operator new(n, t); }
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  try {
    return counted(n, std::size_t(a), __builtin_return_address(0));
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t& t) noexcept { return operator new(n, a, t); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }

using namespace cglab;
using namespace cglab::test;

namespace {
long allocationsInFrames(const std::string& step, const std::vector<std::string>& sets) {
  PreparedStep s = prepare(step, sets);
  Headless::get();  // the GL context, before any GL object
  Renderer renderer;
  gl::Framebuffer fb(80, 60);
  for (int k = 0; k < 3; ++k) renderer.drawFrame(*s.step, s.params, fb, Measure::None);  // meshes, programs, maps
  glFinish();
  allocations = 0;
  counting = true;
  for (int k = 0; k < 5; ++k) renderer.drawFrame(*s.step, s.params, fb, Measure::None);
  counting = false;
  glFinish();
  return allocations.load();
}
}  // namespace

// The count is not blind: a new vector of 100 ints is two allocations.
TEST(Allocation, TheCountSeesEveryNew) {
  counting = true;
  allocations = 0;
  const std::vector<int>* v = new std::vector<int>(100);
  counting = false;
  delete v;
  EXPECT_EQ(allocations.load(), 2);  // the vector and its elements
}

TEST(Allocation, ASteadyFrameOfEveryStepAllocatesNothing) {
  for (const auto& f : steps()) {
    const std::string id = f()->info().id;
    SCOPED_TRACE(id);
    EXPECT_EQ(allocationsInFrames(id, {}), 0) << "allocations in 5 frames of the defaults";
  }
}

// The variants whose draw does more than the defaults': 10.5's tessellated terrain (its error table uploaded
// every frame) and its moon, 10.4 with both sides of the divider in other modes, 10.2's torus.
TEST(Allocation, ASteadyFrameOfTheOtherPathsAllocatesNothing) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"10.5", {"variant=tessellation"}},
      {"10.5", {"object=moon"}},
      {"10.4", {"mip=toksvig", "mip_right=anisotropic"}},
      {"10.2", {"object=torus"}},
  };
  for (const auto& [step, sets] : cases) {
    SCOPED_TRACE(step + " " + sets.front());
    EXPECT_EQ(allocationsInFrames(step, sets), 0) << "allocations in 5 frames";
  }
}
