#include "common/lesson/last_good.h"

namespace cglab {

FrameStats LastGood::draw(Renderer& r, Step& step, const ParamSet& p, gl::Framebuffer& fb, Measure m) {
  if (!good_) good_.emplace(step.params());  // before any frame: the defaults are the last good values
  std::erase_if(refused_, [&](const auto& kv) { return p.str(kv.first) != kv.second.value; });  // changed: tried again
  if (refused_.empty()) {
    try {
      FrameStats stats = r.drawFrame(step, p, fb, m);
      if (good_->revision() != p.revision()) good_ = p;
      return stats;
    } catch (const InputError& e) {
      for (const auto& d : p.decls())  // the files that changed since the last good frame take the blame
        if (d.isText() && p.str(d.name) != good_->str(d.name)) refused_[d.name] = {p.str(d.name), e.what(), good_->str(d.name)};
      if (refused_.empty()) throw;  // a default that does not read, or a file deleted since: said at the top
    }
  }
  shown_ = p;
  for (const auto& [name, refusal] : refused_) shown_.set(name, refusal.drawn);
  return r.drawFrame(step, shown_, fb, m);
}

}  // namespace cglab
