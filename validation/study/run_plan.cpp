#include "validation/study/run_plan.hpp"

#include "core/fnv1a.hpp"
#include "core/types.hpp"
#include "validation/study/commit_stamp.hpp"
#include "validation/study/json_file.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>

namespace dem2d::study {

namespace {

namespace fs = std::filesystem;

// The manifest's lines keep their layout ("kind": "run", one object a line), which scripts
// read with sed and grep (tools/slurm/reproduce.sh); their strings are quoted by nlohmann.
std::string quoted(const std::string& s) { return Json(s).dump(-1, ' ', false, Json::error_handler_t::replace); }

std::string list_json(const std::vector<std::string>& v) {
  std::string o = "[";
  for (std::size_t k = 0; k < v.size(); ++k) o += (k ? ", " : "") + quoted(v[k]);
  return o + "]";
}

const char* stamp_name = "run.json";

// A run's stamp; nullopt when there is none or it cannot be read (the run is then not complete).
std::optional<Json> read_stamp(const RunSpec& r) {
  const std::string path = r.out + "/" + stamp_name;
  if (!fs::exists(path)) return std::nullopt;
  try {
    return read_json_file(path);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::optional<std::string> stamp_string(const Json& s, const char* key) {
  const Json* v = member(s, key);
  return v && v->is_string() ? std::optional<std::string>(v->get<std::string>()) : std::nullopt;
}

bool stamp_matches(const RunSpec& r, const std::string* key) {
  const std::optional<Json> s = read_stamp(r);
  if (!s) return false;
  const Json* seed = member(*s, "seed");
  if (stamp_string(*s, "id") != r.id || stamp_string(*s, "size") != r.size || !seed || !seed->is_number_unsigned() ||
      seed->get<unsigned long>() != r.seed)
    return false;
  if (key && stamp_string(*s, "key") != *key) return false;
  for (const auto& f : run_outputs())
    if (!fs::exists(r.out + "/" + f)) return false;
  return true;
}

}  // namespace

std::vector<RunSpec> plan_runs(const Study& s, const std::string& size, int seeds, const std::string& out) {
  if (seeds < 1) throw InputError(fmt::format("reproduce {}: --seeds {}; expected >= 1", s.name, seeds));
  std::vector<RunSpec> plan;
  if (seeds == 1) {
    plan.push_back({s.name, s.name, size, 0, out});
    return plan;
  }
  for (int k = 1; k <= seeds; ++k)
    plan.push_back({fmt::format("{}/seed_{}", s.name, k), s.name, size, (unsigned long)k,
                    (fs::path(out) / fmt::format("seed_{}", k)).string()});
  return plan;
}

const RunSpec& find_run(const std::vector<RunSpec>& plan, const std::string& id) {
  std::string ids;
  for (const auto& r : plan) {
    if (r.id == id) return r;
    ids += (ids.empty() ? "" : ", ") + r.id;
  }
  throw InputError(fmt::format("reproduce --run {}: no run of that id in this plan (same --size and --seeds as "
                               "the plan); its runs are: {}",
                               id, ids));
}

const std::vector<std::string>& run_outputs() {
  static const std::vector<std::string> f = {"summary.json", "report.md", "items.tsv"};
  return f;
}

std::string plan_line(const RunSpec& r) {
  std::vector<std::string> writes = run_outputs();
  writes.push_back(stamp_name);
  return fmt::format("{{\"kind\": \"run\", \"id\": {}, \"study\": {}, \"size\": {}, \"seed\": {}, \"out\": {}, "
                     "\"needs\": [], \"writes\": {}}}",
                     quoted(r.id), quoted(r.study), quoted(r.size), r.seed, quoted(fs::absolute(r.out).string()),
                     list_json(writes));
}

std::string assemble_line(const std::vector<RunSpec>& plan, const std::string& out) {
  std::vector<std::string> ids;
  for (const auto& r : plan) ids.push_back(r.id);
  return fmt::format("{{\"kind\": \"assemble\", \"id\": {}, \"study\": {}, \"size\": {}, \"out\": {}, \"needs\": {}, "
                     "\"writes\": {}}}",
                     quoted(plan.front().study + "/assemble"), quoted(plan.front().study), quoted(plan.front().size),
                     quoted(fs::absolute(out).string()), list_json(ids), list_json(run_outputs()));
}

std::string run_key() {
  std::uint64_t h = fnv1a_basis;
  std::ifstream exe("/proc/self/exe", std::ios::binary);
  std::vector<char> buf(1 << 16);
  while (exe) {
    exe.read(buf.data(), std::streamsize(buf.size()));
    h = fnv1a(h, buf.data(), std::size_t(exe.gcount()));
  }
  return fmt::format("{} exe {:016x}", source_commit(), h);
}

bool run_complete(const RunSpec& r, const std::string& key) { return stamp_matches(r, &key); }
bool run_present(const RunSpec& r) { return stamp_matches(r, nullptr); }
bool stamped_pass(const RunSpec& r) {
  const std::optional<Json> s = read_stamp(r);
  const Json* pass = s ? member(*s, "pass") : nullptr;
  return pass && pass->is_boolean() && pass->get<bool>();
}

Report execute_run(const Study& s, const RunSpec& r, const Options& base, const std::string& key) {
  fs::create_directories(r.out);
  fs::remove(r.out + "/" + stamp_name);  // not complete until the new stamp is written
  Options o = base;
  o.out = r.out;
  o.size = r.size;
  o.seed = r.seed;
  Report rep = run_study(s, o);
  const std::string tmp = r.out + "/" + stamp_name + ".partial";
  Json stamp = Json::object({{"id", r.id}, {"study", r.study}, {"size", r.size}, {"seed", r.seed}, {"key", key},
                             {"pass", rep.passed()}});
  stamp["wall_s"] = std::strtod(fmt::format("{:.3f}", rep.wall_s).c_str(), nullptr);  // to the millisecond
  write_json_file(stamp, tmp);
  fs::rename(tmp, r.out + "/" + stamp_name);
  return rep;
}

}  // namespace dem2d::study
