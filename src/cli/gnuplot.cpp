#include "gnuplot.hpp"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "cli_error.hpp"
#include "output.hpp"
#include "table.hpp"

namespace flexarm::cli {
namespace {

bool is_executable(const std::string& path) {
  struct stat info {};
  return ::stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode) && ::access(path.c_str(), X_OK) == 0;
}

/// A gnuplot single-quoted string: '' stands for one quote.
std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'') out += '\'';
    out += c;
  }
  return out + "'";
}

/// A POSIX shell single-quoted word.
std::string shell_quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

std::string find_gnuplot() {
  if (const char* forced = std::getenv("FLEXARM_GNUPLOT")) return is_executable(forced) ? forced : "";
  const char* path = std::getenv("PATH");
  std::stringstream folders(path ? path : "/usr/bin:/bin");
  std::string folder;
  while (std::getline(folders, folder, ':')) {
    std::string candidate = (folder.empty() ? "." : folder) + "/gnuplot";
    if (is_executable(candidate)) return candidate;
  }
  return "";
}

std::string gnuplot_script(const Figure& figure, const std::string& svg_path, std::size_t max_points) {
  std::string script;
  const int height = 120 + 380 * static_cast<int>(figure.size());
  script += "set terminal svg size 800," + std::to_string(height) +
            " dynamic enhanced font 'Helvetica,13' background rgb 'white'\n";
  script += "set output " + quoted(svg_path) + "\n";
  script += "set encoding utf8\nset grid\n";
  std::size_t block = 0;
  for (const Plot& plot : figure) {
    for (const Series& series : plot.series) {
      const std::size_t n = series.x.size();
      const std::size_t stride = n > max_points ? (n + max_points - 1) / max_points : 1;
      script += "$d" + std::to_string(block++) + " << EOD\n";
      for (std::size_t i = 0; i < n; ++i) {
        if (std::isnan(series.x[i])) {
          script += '\n';  // a blank line: gnuplot starts a new polyline
          continue;
        }
        const bool keep = i % stride == 0 || i + 1 == n || std::isnan(series.x[i + 1]) || (i > 0 && std::isnan(series.x[i - 1]));
        if (!keep) continue;
        append_number(script, series.x[i]);
        script += ' ';
        append_number(script, series.y[i]);
        script += '\n';
      }
      script += "EOD\n";
    }
  }
  if (figure.size() > 1) script += "set multiplot layout " + std::to_string(figure.size()) + ",1\n";
  block = 0;
  for (const Plot& plot : figure) {
    script += "set title " + quoted(plot.title) + "\n";
    script += "set xlabel " + quoted(plot.xlabel) + "\nset ylabel " + quoted(plot.ylabel) + "\n";
    script += plot.equal_axes ? "set size ratio -1\n" : "set size noratio\n";
    script += plot.key == "off" ? std::string("unset key\n") : "set key " + plot.key + " box opaque\n";
    if (plot.log_x) script += "set logscale x\n";
    script += "plot ";
    for (std::size_t s = 0; s < plot.series.size(); ++s) {
      const Series& series = plot.series[s];
      if (s) script += ", \\\n     ";
      script += "$d" + std::to_string(block++) + " using 1:2 with " + series.style + " lw 2";
      if (!series.dash.empty()) script += " " + series.dash;
      script += series.title.empty() ? std::string(" notitle") : " title " + quoted(series.title);
    }
    script += "\n";
    if (plot.log_x) script += "unset logscale x\n";
  }
  if (figure.size() > 1) script += "unset multiplot\n";
  script += "unset output\n";
  return script;
}

std::unique_ptr<AtomicFile> render_svg(const Figure& figure, const std::string& path) {
  const std::string program = find_gnuplot();
  if (program.empty())
    throw Failure("cannot draw '" + path + "': gnuplot is not installed (Debian: apt-get install gnuplot-nox)");
  auto svg = std::make_unique<AtomicFile>(path);
  char error_log[] = "/tmp/flexarm-gnuplot-XXXXXX";
  const int log_descriptor = ::mkstemp(error_log);
  if (log_descriptor < 0) throw Failure("cannot draw '" + path + "': cannot create a temporary file in /tmp");
  ::close(log_descriptor);
  const std::string command = shell_quoted(program) + " >/dev/null 2>" + shell_quoted(error_log);
  FILE* pipe = ::popen(command.c_str(), "w");
  if (!pipe) {
    ::unlink(error_log);
    throw Failure("cannot draw '" + path + "': cannot start gnuplot");
  }
  const std::string script = gnuplot_script(figure, svg->temporary_path());
  // A gnuplot that dies early must give a message, not a SIGPIPE.
  void (*previous)(int) = std::signal(SIGPIPE, SIG_IGN);
  const bool sent = std::fwrite(script.data(), 1, script.size(), pipe) == script.size();
  const int status = ::pclose(pipe);
  std::signal(SIGPIPE, previous);
  std::string first_error;
  {
    std::ifstream log(error_log);
    std::string line;
    while (std::getline(log, line))
      if (line.find_first_not_of(" \t^") != std::string::npos) {
        first_error = line;
        break;
      }
  }
  ::unlink(error_log);
  if (!sent || status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw Failure("cannot draw '" + path + "': gnuplot failed" + (first_error.empty() ? std::string() : ": " + first_error));
  struct stat info {};
  if (::stat(svg->temporary_path().c_str(), &info) != 0 || info.st_size == 0)
    throw Failure("cannot draw '" + path + "': gnuplot wrote nothing");
  return svg;
}

}  // namespace flexarm::cli
