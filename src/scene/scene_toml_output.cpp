// Scene file: the [output] table (file, recording and snapshot intervals, checkpoints).
#include "scene/scene_reader.hpp"

#include <string>

namespace dem2d::scene_detail {

void Reader::read_output() {
  const toml::table* ot = Tbl{c, root, ""}.table("output");
  if (!ot) return;
  Tbl t{c, *ot, "output"};
  t.check_keys({"file", "every", "snapshot_every", "checkpoint_every"});
  if (auto f = t.str("file")) {
    t.require("file", !f->empty(), "the path of the output file");
    s.output.file = *f;
  }
  auto interval = [&](const std::string& k, double& out, const std::string& zero) {
    if (auto v = t.num(k)) {
      t.require(k, *v >= 0, "an interval >= 0 in seconds (0: " + zero + ")");
      out = *v;
    }
  };
  interval("every", s.output.every, "every step");
  interval("snapshot_every", s.output.snapshot_every, "first and last only");
  interval("checkpoint_every", s.output.checkpoint_every, "none");
}

}  // namespace dem2d::scene_detail
