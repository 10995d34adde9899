// The reader of a scene file's parts into a Scene, one member per part (defined by part in
// scene_toml_<part>.cpp), and the contact keys that materials, interactions and walls share.
// Private to the scene reader.
#pragma once
#include "scene/toml_table.hpp"

#include <string>
#include <utility>
#include <vector>

namespace dem2d::scene_detail {

// ---------------------------------------------------------------------------------------
// Contact parameters (materials, interactions, walls): keys, ranges and the mixing rule are
// the rows of contact/contact_param_table.cpp.

// Reads the contact keys present in t over `p` (which holds the defaults). mu_k given
// without mu_s is kept; mu_s given without mu_k sets mu_k = mu_s (the one-mu laws).
void read_contact(const Tbl& t, ContactParams& p);

// The checks that involve more than one key. `what` names the owner ("materials.sand").
void check_contact(const Ctx& c, const toml::node* n, const std::string& what,
                   const ContactParams& p);

// ---------------------------------------------------------------------------------------
// The parts of the file.

struct Reader {
  Ctx& c;
  Scene& s;
  const toml::table& root;

  // Whether the number of grains is known here (inline grains only, no snapshot file).
  bool grain_count_known() const { return s.grains.snapshot_file.empty(); }
  index_t grain_count() const {
    std::size_t n = s.grains.inline_grains.size();
    for (const auto& ch : s.bonds.chains) n += std::size_t(ch.n);
    return static_cast<index_t>(n);
  }

  // A grain index in range (when the count is known here); `at` is the node to point at when
  // the index is an element of the key's array.
  void check_grain_index(const Tbl& t, const std::string& k, long long i,
                         const toml::node* at = nullptr) const;

  // top-level keys, [model], [neighbour], [time_step] (scene_toml_model.cpp)
  void read_top();
  void read_model();
  void read_neighbour();
  void read_time_step();
  // [[materials]], [[interactions]] (scene_toml_materials.cpp)
  void read_materials();
  const MaterialSpec* material_ref(const Tbl& t, const std::string& k, const std::string& name) const;
  void read_interactions();
  // [[groups]], [grains], [bonds] (scene_toml_grains.cpp)
  void read_groups();
  std::string group_ref(const Tbl& t, const std::string& k, const std::string& name) const;
  std::string default_group(const Tbl& t) const;
  void read_grains();
  void read_bonds();
  // [[walls]] (scene_toml_walls.cpp)
  void read_servo(const Tbl& wt, WallSpec& w);
  void read_walls();
  index_t wall_index_ref(const Tbl& t, const std::string& k, const std::string& name,
                         const toml::node* at) const;
  // [output] (scene_toml_output.cpp)
  void read_output();
  // [[stages]] and the keys their set tables may change (scene_toml_stages.cpp)
  void check_quantity(const Tbl& t, const std::string& k, const std::string& q) const;
  void flatten_set(const toml::table& t, const std::string& prefix,
                   std::vector<std::pair<std::string, const toml::node*>>& out) const;
  void read_stages();
  static bool is_vector_key(const SettingTarget& t);
  std::string why_not_settable(const std::string& key) const;
  std::string check_change(SettingChange& ch, std::vector<MaterialSpec>& mats,
                           std::vector<WallSpec>& walls) const;
  // [[probes]] (scene_toml_probes.cpp)
  void read_probes();
};

}  // namespace dem2d::scene_detail
