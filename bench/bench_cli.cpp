// The whole `flexarm plan` process, as a user runs it: start, plan, sample, write the CSV atomically, exit.
// In the same run: the baselines a process cannot beat, a C hello-world (bench/hello_world_c.c), a C++ one
// (bench/hello_world.cpp) and /bin/true;
// `flexarm --version` (start-up only); the plan at 1, 10 and 20 kHz into a file, and at 20 kHz into /dev/null (the
// CSV formatted and streamed, nothing stored); and the work alone, the same command through
// run_cli() inside this process. Start-up is the process's time less the in-process one. The processes' own CPU
// time is the counter child_cpu_ms (the CPU column is this program's).
// Also the whole `flexarm identify` process on a 40 s, 1 kHz record (the fit of bench_identification.cpp, plus
// reading the CSV and writing the parameter file).
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "../tests/cli/experiment_files.hpp"
#include "run_cli.hpp"

#ifndef FLEXARM_CLI_BINARY
#error "FLEXARM_CLI_BINARY must name the flexarm executable"
#endif
#ifndef FLEXARM_HELLO_WORLD_C_BINARY
#error "FLEXARM_HELLO_WORLD_C_BINARY must name the C hello-world executable"
#endif
#ifndef FLEXARM_HELLO_WORLD_BINARY
#error "FLEXARM_HELLO_WORLD_BINARY must name the hello-world executable"
#endif

extern char** environ;

namespace {

/// Runs the program with stdout and stderr sent to /dev/null; aborts the benchmark on a non-zero exit. Returns the
/// child's CPU time (user + system) [ms]: on a loaded machine a steadier measure than the wall time.
double run(benchmark::State& state, std::vector<std::string> args) {
  std::vector<char*> argv;
  for (auto& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int started = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (started != 0) {
    state.SkipWithError("cannot start the program");
    return 0;
  }
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) state.SkipWithError("the program failed");
  const auto ms = [](const timeval& t) { return 1e3 * static_cast<double>(t.tv_sec) + 1e-3 * static_cast<double>(t.tv_usec); };
  return ms(usage.ru_utime) + ms(usage.ru_stime);
}

/// Runs the program once per iteration; the counter child_cpu_ms is its mean CPU time.
void time_process(benchmark::State& state, const std::vector<std::string>& args) {
  double cpu = 0;
  for (auto _ : state) cpu += run(state, args);
  state.counters["child_cpu_ms"] = benchmark::Counter(cpu, benchmark::Counter::kAvgIterations);
}

std::string scratch() {
  static const std::string folder = [] {
    char pattern[] = "/tmp/flexarm-bench-cli-XXXXXX";
    return std::string(mkdtemp(pattern));
  }();
  return folder;
}

/// flexarm plan's arguments: the paper's 90 deg in 2 s (n_e = 3, degree 19) at `rate` Hz into a file.
std::vector<std::string> plan_arguments(const std::string& program, benchmark::State& state) {
  const std::string rate = std::to_string(state.range(0));
  return {program, "plan", "--rate", rate, "-o", scratch() + "/plan-" + rate + ".csv"};
}

void BM_true(benchmark::State& state) { time_process(state, {"/bin/true"}); }

void BM_hello_world_c(benchmark::State& state) { time_process(state, {FLEXARM_HELLO_WORLD_C_BINARY}); }

void BM_hello_world(benchmark::State& state) { time_process(state, {FLEXARM_HELLO_WORLD_BINARY}); }

void BM_flexarm_version(benchmark::State& state) { time_process(state, {FLEXARM_CLI_BINARY, "--version"}); }

void BM_flexarm_plan(benchmark::State& state) {
  time_process(state, plan_arguments(FLEXARM_CLI_BINARY, state));
  state.counters["rows"] = static_cast<double>(2 * state.range(0) + 1);
}

/// The plan into /dev/null: written in place, so the figure is planning, sampling and formatting alone.
void BM_flexarm_plan_dev_null(benchmark::State& state) {
  const std::string rate = std::to_string(state.range(0));
  time_process(state, {FLEXARM_CLI_BINARY, "plan", "--rate", rate, "-o", "/dev/null"});
  state.counters["rows"] = static_cast<double>(2 * state.range(0) + 1);
}

/// The same plan through run_cli() in this process: planning, sampling and the CSV file, without the start-up.
void BM_run_cli_plan(benchmark::State& state) {
  std::vector<std::string> args = plan_arguments("flexarm", state);
  std::vector<char*> argv;
  for (auto& arg : args) argv.push_back(arg.data());
  for (auto _ : state) {
    std::ostringstream out, err;
    if (flexarm::cli::run_cli(static_cast<int>(argv.size()), argv.data(), out, err) != 0)
      state.SkipWithError("run_cli failed");
  }
  state.counters["rows"] = static_cast<double>(2 * state.range(0) + 1);
}

/// A 40 s, 1 kHz record of the 1-80 Hz experiment on the simulated 10-mode arm (tests/identification), made once:
/// the torque `flexarm excite` wrote, the arm's measured response beside it.
const std::string& identification_record() {
  static const std::string path = [] {
    const std::string torque = scratch() + "/exc.csv", record = scratch() + "/run.csv";
    std::vector<std::string> args = {"flexarm", "excite", "--band", "1,80", "--duration", "40", "--rate", "1000",
                                     "--torque-limit", "1", "-o", torque};
    std::vector<char*> argv;
    for (auto& arg : args) argv.push_back(arg.data());
    std::ostringstream out, err;
    if (flexarm::cli::run_cli(static_cast<int>(argv.size()), argv.data(), out, err) != 0) return std::string();
    const double rate = 1000;
    cli_test::write_record(record, flexarm::testing::measure(flexarm::testing::simulate_experiment(
                                       flexarm::testing::ten_mode_arm(), cli_test::excitation_from_csv(torque, rate)),
                                                             1.0));
    return record;
  }();
  return path;
}

/// The whole `flexarm identify` process on that record: read 40000 rows, fit, write the parameter file.
void BM_flexarm_identify(benchmark::State& state) {
  const std::string& record = identification_record();
  if (record.empty()) {
    state.SkipWithError("flexarm excite failed");
    return;
  }
  time_process(state, {FLEXARM_CLI_BINARY, "identify", "--data", record, "-o", scratch() + "/arm.yaml"});
}

}  // namespace

BENCHMARK(BM_true)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_hello_world_c)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_hello_world)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_flexarm_version)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_flexarm_plan)->Arg(1000)->Arg(10000)->Arg(20000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_flexarm_plan_dev_null)->Arg(20000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_run_cli_plan)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_flexarm_identify)->Unit(benchmark::kMillisecond)->UseRealTime();
