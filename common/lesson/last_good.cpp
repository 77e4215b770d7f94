#include "common/lesson/last_good.h"

namespace cglab {

void LastGood::remember(const ParamSet& p) {
  for (const auto& d : p.decls())
    if (d.isText()) good_[d.name] = p.str(d.name);
}

FrameStats LastGood::draw(Renderer& r, Step& step, const ParamSet& p, gl::Framebuffer& fb, Measure m) {
  if (!started_) remember(ParamSet(step.params())), started_ = true;  // before any frame: the defaults are the last good ones
  std::erase_if(refused_, [&](const auto& kv) { return p.str(kv.first) != kv.second.value; });  // changed: tried again
  if (refused_.empty()) {
    try {
      FrameStats stats = r.drawFrame(step, p, fb, m);
      if (goodRevision_ != p.revision()) remember(p), goodRevision_ = p.revision();
      return stats;
    } catch (const InputError& e) {
      for (const auto& [name, good] : good_)  // the files that changed since the last good frame take the blame
        if (p.str(name) != good) refused_[name] = {p.str(name), e.what(), good};
      if (refused_.empty()) throw;  // a default that does not read, or a file deleted since: said at the top
    }
  }
  shown_ = p;
  for (const auto& [name, refusal] : refused_) shown_.set(name, refusal.drawn);
  return r.drawFrame(step, shown_, fb, m);
}

}  // namespace cglab
