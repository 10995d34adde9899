// Scene file: the contact keys of materials, interactions and walls (read and checked), and the
// [[materials]] and [[interactions]] tables.
#include "scene/scene_reader.hpp"

#include "contact/contact_param_table.hpp"

#include <string>
#include <vector>

namespace dem2d::scene_detail {

// Contact parameters (materials, interactions, walls): keys, ranges and the mixing rule are
// the rows of contact/contact_param_table.cpp.

void read_contact(const Tbl& t, ContactParams& p) {
  for (const auto& row : contact_param_table()) {
    if (auto v = t.num(row.key)) {
      t.require(row.key, row.in_range(*v), row.expected);
      row.ref(p) = *v;
    }
  }
  if (t.has("mu_s") && !t.has("mu_k")) p.tangential.mu_k = p.tangential.mu_s;
}

void check_contact(const Ctx& c, const toml::node* n, const std::string& what,
                   const ContactParams& p) {
  // the ranges and cross-key rules of each law's group (contact/contact_param_table.hpp)
  try {
    validate_contact(p, what);
  } catch (const InputError& e) {
    fail(c, n, e.what());
  }
}

void Reader::read_materials() {
  const toml::array* a = Tbl{c, root, ""}.array("materials");
  if (!a) return;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::table& et = element_table(c, *a, i, "materials");
    Tbl t{c, et, element_path("materials", et, i, true)};
    std::vector<std::string> keys = {"name", "density"};
    keys.insert(keys.end(), contact_param_keys().begin(), contact_param_keys().end());
    t.check_keys(keys);
    MaterialSpec m;
    if (auto n = t.str("name")) m.name = *n;
    else t.missing("name", "the material's name, used by groups, interactions and walls");
    check_unique_name(t, "material", m.name, names_of(s.materials));
    if (auto d = t.num("density")) {
      t.require("density", *d > 0, "a positive density in kg/m^3");
      m.density = *d;
    }
    if (!t.has("kn")) t.missing("kn", "normal stiffness in N/m per m");
    read_contact(t, m.contact);
    check_contact(c, &et, t.path, m.contact);
    s.materials.push_back(m);
  }
}

const MaterialSpec* Reader::material_ref(const Tbl& t, const std::string& k, const std::string& name) const {
  if (auto m = find_named(s.materials, name)) return m;
  const auto all = names_of(s.materials);
  t.bad(k, "the name of a material (" + (all.empty() ? std::string("none is defined") : join(all)) +
               ")" + hint(name, all));
}

void Reader::read_interactions() {
  const toml::array* a = Tbl{c, root, ""}.array("interactions");
  if (!a) return;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::table& et = element_table(c, *a, i, "interactions");
    Tbl t{c, et, "interactions[" + std::to_string(i) + "]"};
    std::vector<std::string> keys = {"materials"};
    keys.insert(keys.end(), contact_param_keys().begin(), contact_param_keys().end());
    t.check_keys(keys);
    const toml::array* pair = t.array("materials");
    if (!pair) t.missing("materials", "the two material names, [\"a\", \"b\"]");
    if (pair->size() != 2 || !(*pair)[0].is_string() || !(*pair)[1].is_string())
      t.bad("materials", "two material names, [\"a\", \"b\"]");
    InteractionSpec in;
    in.material_a = *(*pair)[0].value<std::string>();
    in.material_b = *(*pair)[1].value<std::string>();
    const MaterialSpec* ma = material_ref(t, "materials", in.material_a);
    const MaterialSpec* mb = material_ref(t, "materials", in.material_b);
    if (in.material_a == in.material_b)
      t.bad("materials", "two different materials (a material's own contacts use its own keys)");
    for (const auto& o : s.interactions)
      if ((o.material_a == in.material_a && o.material_b == in.material_b) ||
          (o.material_a == in.material_b && o.material_b == in.material_a))
        t.bad("materials", "a pair not given by an earlier [[interactions]]");
    // Keys not given take the mix of the two materials (scene.hpp, InteractionSpec), the
    // rule build_world uses for a pair without an interaction.
    in.contact = mix_contact(ma->contact, mb->contact);
    read_contact(t, in.contact);
    check_contact(c, &et, t.path + " (" + in.material_a + "-" + in.material_b + ")", in.contact);
    s.interactions.push_back(in);
  }
}

}  // namespace dem2d::scene_detail
