#include "plot/gnuplot.hpp"

#include "core/types.hpp"

#include <fmt/format.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

extern char** environ;

namespace dem2d::plot {

namespace fs = std::filesystem;

namespace {
std::atomic<int> g_vector_format{static_cast<int>(VectorFormat::svg)};
}

void set_vector_format(VectorFormat f) { g_vector_format = static_cast<int>(f); }
VectorFormat vector_format() { return static_cast<VectorFormat>(g_vector_format.load()); }

OutputFiles prepare_output(const std::string& out_png) {
  const fs::path p(out_png);
  if (out_png.empty() || p.extension() != ".png" || p.stem().empty())
    throw InputError(fmt::format(
        "picture output '{}': expected a file name ending in .png (the .svg, .dat and .gp "
        "files are written beside it)",
        out_png));
  const fs::path dir = p.parent_path();
  if (!dir.empty()) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir))
      throw InputError(fmt::format("picture output '{}': cannot create the folder '{}' ({})",
                                   out_png, dir.string(),
                                   ec ? ec.message() : std::string("not a directory")));
  }
  // The script names its files relative to its own folder and gnuplot runs there, so a report
  // folder can be moved or cloned and `gnuplot x.gp` inside it redraws the picture.
  std::error_code ec;
  fs::path stem = fs::absolute(p, ec);
  if (ec) stem = p;
  stem.replace_extension();
  const char* vec = vector_format() == VectorFormat::pdf ? ".pdf" : ".svg";
  return {stem.string() + ".png", stem.string() + vec, stem.string() + ".dat",
          stem.string() + ".gp"};
}

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'') q += "''";
    else if (c == '\n' || c == '\r') q += ' ';  // a newline would end the command
    else q += c;
  }
  return q + "'";
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError(fmt::format("cannot open '{}' for writing", path));
  out << text;
  out.close();
  if (!out) throw InputError(fmt::format("cannot write '{}' (disk full?)", path));
}

void run_gnuplot(const std::string& script_path) {
  // posix_spawn rather than std::system: no shell to quote paths for, and safe to call from a
  // multi-threaded (OpenMP) program. stderr comes back through a pipe; stdout is discarded.
  int pipefd[2];
  if (pipe(pipefd) != 0)
    throw InputError(fmt::format("gnuplot {}: cannot create a pipe ({})", script_path,
                                 std::strerror(errno)));
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&fa, pipefd[1], STDERR_FILENO);
  posix_spawn_file_actions_addclose(&fa, pipefd[0]);
  posix_spawn_file_actions_addclose(&fa, pipefd[1]);
  // run in the script's folder: the script names its data and pictures relative to it
  const fs::path script(script_path);
  const std::string dir = script.has_parent_path() ? script.parent_path().string() : std::string(".");
  posix_spawn_file_actions_addchdir_np(&fa, dir.c_str());
  std::string prog = "gnuplot", arg = script.filename().string();
  char* argv[] = {prog.data(), arg.data(), nullptr};
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, "gnuplot", &fa, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&fa);
  close(pipefd[1]);
  if (rc != 0) {
    close(pipefd[0]);
    throw InputError(fmt::format(
        "cannot run gnuplot for '{}' ({}); expected gnuplot (Debian package gnuplot-nox) on PATH",
        script_path, std::strerror(rc)));
  }
  std::string err;
  char buf[4096];
  for (;;) {
    const ssize_t k = read(pipefd[0], buf, sizeof buf);
    if (k > 0) err.append(buf, static_cast<std::size_t>(k));
    else if (k == 0 || errno != EINTR) break;
  }
  close(pipefd[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const std::string how = WIFEXITED(status) ? fmt::format("exit status {}", WEXITSTATUS(status))
                                              : std::string("killed by a signal");
    if (WIFEXITED(status) && WEXITSTATUS(status) == 127)
      err += "\n(status 127: gnuplot not found; install gnuplot-nox)";
    throw InputError(fmt::format("gnuplot '{}' failed ({}):\n{}", script_path, how, err));
  }
}

// A file's name inside its folder (what the script, run in that folder, calls it).
std::string name(const std::string& path) { return fs::path(path).filename().string(); }

void render(const OutputFiles& f, const std::string& data, const std::string& settings,
            const std::string& plot_command) {
  write_file(f.dat, data);
  const std::string& cmd = plot_command;
  // noenhanced: titles and labels such as "sigma_v" are printed as written, not subscripted.
  std::string gp = "# written by dem2d::plot; run `gnuplot " + fs::path(f.gp).filename().string() +
                   "` to redraw\nreset\nset encoding utf8\n" +
                   "datafile = " + quote(name(f.dat)) + "\n" + settings + "\n";
  gp += "set terminal pngcairo size 1000,800 noenhanced font ',12'\nset output " + quote(name(f.png)) +
        "\n" + cmd + "\nunset output\n";
  // The vector file has the PNG's layout: 1000 x 800 px, i.e. 10 x 8 in at 100 dpi for PDF.
  const bool pdf = fs::path(f.vector).extension() == ".pdf";
  gp += std::string(pdf ? "set terminal pdfcairo size 10in,8in noenhanced font ',12'"
                        : "set terminal svg size 1000,800 noenhanced dynamic font ',12'") +
        "\nset output " + quote(name(f.vector)) + "\n" + cmd + "\nunset output\n";
  write_file(f.gp, gp);
  // Remove stale pictures so the check below sees this run's files only.
  std::error_code ec;
  fs::remove(f.png, ec);
  fs::remove(f.vector, ec);
  run_gnuplot(f.gp);
  for (const std::string& out : {f.png, f.vector}) {
    if (!fs::exists(out) || fs::file_size(out) == 0)
      throw InputError(fmt::format("gnuplot '{}' ran but wrote no picture '{}'", f.gp, out));
  }
}

}  // namespace dem2d::plot
