#!/usr/bin/env python3
"""Writes docs/benchmarks.md, the project's one table of timings, from one run of the Google Benchmark programs in
bench/ (each once, --benchmark_format=json --benchmark_repetitions=N), and from the same run the README's speed table
between its two markers. A row: the median CPU and wall time over the repetitions, their spread, the counters. The
header records the machine (/proc/cpuinfo, cores, the build's compiler and flags), the load and the command. The raw
JSON stays in BUILD_DIR/benchmark-json/: --from-json renders that run again (new wording, the same numbers).

Usage: python3 scripts/benchmark_table.py [BUILD_DIR] [--repetitions N] [--from-json] [--no-readme]
BUILD_DIR is the release build (default build/release) with the PROGRAMS below built. Standard library only.
"""
import argparse
import datetime
import json
import os
import pathlib
import re
import shlex
import statistics
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
PAGE = ROOT / "docs" / "benchmarks.md"
README = ROOT / "README.md"
README_BEGIN = "<!-- benchmark_table.py: the speed table begins; generated from docs/benchmarks.md's run -->"
README_END = "<!-- benchmark_table.py: the speed table ends -->"

# The programs in the page's order: (program, section title, what the section measures; no number in the prose).
PROGRAMS = [
    ("bench_planner", "Planning and evaluation",
     "the core (`flexarm::flexarm`): planning the paper's 90° move in T = 2 s, replanning it after a knock, the "
     "longest state-to-state transfer of [state_to_state.md](state_to_state.md), the end check's exact response, "
     "and the real-time evaluators (`Plan`, the plan table and the held-torque table of "
     "[embedded.md](embedded.md)), each beside its baseline in the same run: the naive planner of "
     "`tests/support/naive_planner.hpp` (monomial profile, Vandermonde coefficients, Q inverted by LU at every "
     "sample), a fresh plan of the remaining time, or Duhamel's integral for every mode. The evaluators step t by "
     "1 ms over the move."),
    ("bench_modes", "The modal model",
     "`ModalModel<double>::from_arm` for n_e = 3, 10 and 40, beside a naive baseline: the characteristic equation "
     "as printed (plain sinh/cosh), a coarse scan with bisection, the 4×4 boundary system of eq. (1) by LU and "
     "Simpson normalisation; its counters `freq_rel_err` and `gain_rel_err` are its worst relative errors "
     "against flexarm in the frequencies and in the input gains φ_i'(0) (which break down for high modes, where sinh "
     "and cosh cancel). Beside them, the arm of [elastic_joint.md](elastic_joint.md) "
     "(Mp = 2 kg) behind its elastic joint and with a rigid joint."),
    ("bench_simulation", "Simulation",
     "the paper's example over [0, 4 s] with 1 kHz output (4001 samples), on a 3-mode and a 10-mode plant: CVODE "
     "(BDF and Adams, rtol 1e-10) beside a fixed-step RK4 written in the benchmark, each with its steps, right-hand "
     "side evaluations and the residual it finds (`tail_energy_ratio`: the vibration energy after T over its peak "
     "during the move). For this small linear system with a smooth torque a well-chosen fixed step is cheaper, as "
     "CVODE spends its time in its own dense solves and norms; what CVODE gives is error control (no step to guess, "
     "a stated tolerance), laws with kinks or saturation, and clear failures ([simulation.md](simulation.md))."),
    ("bench_two_link", "The two-link arm",
     "the laboratory arm of [two_link.md](two_link.md), 90°/90° in 2 s, planned on the nonlinear model (Newton from "
     "the linearised plan: 11 trajectories integrated for n_e = 2) beside its baseline, the plan of the arm "
     "linearised at the mid elbow angle (5 trajectories). The cost is the RK4 integration of the deflection, whose "
     "steps grow with the highest frequency (ω_n h ≤ 0.02) and whose count with the 2 n_e columns of Newton's "
     "finite-difference Jacobian."),
    ("bench_optimization", "Optimisation and comparison",
     "the optimised profiles of [optimization.md](optimization.md) and [optimal_profiles.md](optimal_profiles.md) on "
     "the paper's arm, 90°, beside the 19th-degree plan they are measured against. The `side_by_side` rows solve "
     "each problem of the steps family three ways: by the smooth family as `flexarm compare` sets it (the grid LP on "
     "32 intervals, the band on 9 samples), by the steps family's feasibility-form LP, and by a dense formulation of "
     "the same LP (|τ_k| ≤ p as two rows a step; for the robust problem the band's whole grid as rows, one LP at the "
     "answer). Counters: `T_s` the move's duration [s], `peak_Nm` its peak torque [N m], `LPs` the linear programs "
     "solved. The slow cases run a fixed number of iterations."),
    ("bench_identification", "Identification",
     "`identify()` on a 40 s, 1 kHz record of the 10-mode paper arm (encoder noise 1e-5 rad, torque noise 0.5 %) "
     "under the default 1–80 Hz multisine, and under white torque (the whole-record estimate), beside the FFTs "
     "alone of every period of the torque and of θ_c, which any frequency-domain method needs "
     "([identification.md](identification.md))."),
    ("bench_cli", "The command-line tool",
     "whole processes, start to exit, beside the baselines a process cannot beat (`/bin/true`, the C and C++ "
     "hello-worlds `bench/hello_world_c.c` and `bench/hello_world.cpp`), and the same `plan` command through "
     "`run_cli()` inside the benchmark's process (the "
     "work without the start-up). The CPU column is the benchmark program's own; a process's CPU time (user + "
     "system) is the counter `child_cpu_ms`, the steadier figure on a loaded machine. With "
     "`FLEXARM_STATIC_DEPENDENCIES` ([development.md](development.md#presets-and-options)) the build tree's tool "
     "links SUNDIALS, CLP (with LAPACK and BLAS), yaml-cpp and the C++ runtime statically, and loads only the C "
     "library and libm at start-up. The `identify` record is the experiment of "
     "[identification.md](identification.md#the-command-line-workflow)."),
]

# What each benchmark measures: (pattern on its name without the option suffixes, description with the groups).
DESCRIPTIONS = [
    (r"plan_flexarm/(\d+)", "the paper's move planned, n_e = {0} (degree 4 n_e + 7), the end check included"),
    (r"plan_naive/(\d+)",
     "baseline: the naive set-up, n_e = {0} (it defers its work, and its answers, to every sample)"),
    (r"replan/modes:3/t_now_tenths/(\d+)", "`replan()` from a knocked state at t = {0:tenths} s (n_e = 3)"),
    (r"replan_into_table/float/modes:3/t_now_tenths/(\d+)",
     "`replan_into_table()` into a `PlanTable<float, 3, 1, 128>`, knocked at t = {0:tenths} s"),
    (r"rest_to_rest/modes:3/t_now_tenths/(\d+)",
     "baseline: a fresh rest-to-rest plan of the {0:left} s left (degree 19)"),
    (r"state_to_state/T:100/modes/(\d+)",
     "state to state, from a moving and vibrating state to rest in T = 100 s, n_e = {0}, the end check included"),
    (r"torque_response_flexarm/(\d+)",
     "the exact response to the plan's torque (the end check's, at 1e-13), n_e = {0}"),
    (r"torque_response_quadrature/(\d+)",
     "baseline: Duhamel's integral for every mode, in closed form against the torque's Chebyshev moments, n_e = {0}"),
    (r"evaluate_full_sample/fixed_modes:3",
     "`Plan<double, 3>::evaluate`: one full sample (τ, τ', y, θ, θ_c, y_t, δ with rates and accelerations)"),
    (r"evaluate_full_sample/dynamic_modes:3", "`Plan<double>::evaluate` (n_e = 3 at run time): one full sample"),
    (r"evaluate_control_reference/modes:3", "`Plan::control_reference`: τ_d, θ_c,d, θ̇_c,d for eq. (15)"),
    (r"evaluate_torque_only/modes:3", "`Plan::torque`: the torque alone"),
    (r"evaluate_torque_naive/modes:3", "baseline: the naive torque (Q inverted by LU at each sample)"),
    (r"whole_profile_flexarm/(\d+)", "a whole 2 s profile at {0} Hz, full samples"),
    (r"whole_profile_naive/(\d+)", "baseline: the naive torque alone on the same {0} Hz grid"),
    (r"table_full_sample/(\w+)/modes:3", "`PlanTable<{0}, 3, 1, 20>::evaluate`: one full sample"),
    (r"table_control_reference/(\w+)/modes:3", "`PlanTable<{0}, 3, 1, 20>::control_reference`"),
    (r"held_torque/held_table_by_tick/float/ticks:2000",
     "held torque of 2000 ticks: `HeldTorqueTable<float, 3, 2000, 16>::evaluate_tick`, a full sample by tick"),
    (r"held_torque/held_table_at_time/float/ticks:2000",
     "the same table's `evaluate(t)`, at a time inside a tick"),
    (r"held_torque/plan_table_at_time/float/pieces:2000",
     "the same plan as a `PlanTable<float, 3, 2000, 16>` of 2000 pieces, `evaluate(t)` "
     "(a linear search for the piece)"),
    (r"held_torque/plan_evaluate/double/ticks:2000",
     "the same plan's `Plan<double>::evaluate` "
     "(closed form from its tick: a sine, a cosine and an exponential a mode)"),
    (r"flexarm_from_arm/(\d+)", "`ModalModel::from_arm`, the paper's arm, n_e = {0}"),
    (r"naive_baseline/(\d+)", "baseline: plain sinh/cosh, scan and bisection, n_e = {0}"),
    (r"elastic_joint_from_arm/(\d+)", "the modal model behind an elastic joint, n_e = {0}"),
    (r"rigid_joint_from_arm/(\d+)", "baseline: the same arm with a rigid joint, n_e = {0}"),
    (r"BM_CvodeBdf/(\d+)", "CVODE BDF, rtol 1e-10, a {0}-mode plant"),
    (r"BM_CvodeAdams/(\d+)", "CVODE Adams, rtol 1e-10, a {0}-mode plant"),
    (r"BM_FixedStepRk4/(\d+)/(\d+)", "baseline: RK4 with a fixed step, {1} steps a millisecond, a {0}-mode plant"),
    (r"two_link_plan_nonlinear/(\d+)", "the plan on the nonlinear model, n_e = {0}"),
    (r"two_link_plan_linearized/(\d+)", "baseline: the plan of the linearised arm, n_e = {0}"),
    (r"baseline_polynomial_plan/(\d+)", "baseline: the polynomial plan of degree 4 n_e + 7, n_e = {0}"),
    (r"bang_coast_bang_plan/(\d+)", "bang-coast-bang plan, n_e = {0}"),
    (r"shaped_bang_bang_zvd", "ZVD-shaped bang-bang, τ_max = 1 N m"),
    (r"minimum_peak_lp/(\d+)", "minimum peak, T = 2 s, smooth family (refined LP), n_e = {0}"),
    (r"piecewise_constant_lp_400", "minimum peak over piecewise-constant torques, 400 steps (the dense LP)"),
    (r"minimum_time_search/(\d+)", "minimum time, smooth family (refined LP, 32 uniform intervals), τ_max = {0} N m"),
    (r"robust_minimum_time_search/(\d+)",
     "robust minimum time (±15 %, V = 5 %), smooth family (grid LP, 32 intervals), τ_max = {0} N m"),
    (r"compare_methods_all", "`compare_methods`, all ten methods, τ_max = 1 N m"),
    (r"compare_methods_fast", "`compare_methods`, the seven methods without an LP"),
    (r"side_by_side/(\w+)/(\w+)", "{0:problem}: {1:implementation}"),
    (r"smooth_minimum_peak/refined:1", "minimum peak, T = 2 s, smooth family: the refined LP (the default)"),
    (r"smooth_minimum_peak/refined:0", "minimum peak, T = 2 s, smooth family: the grid LP on 64 intervals"),
    (r"smooth_minimum_time/refined:1", "minimum time, τ_max = 1 N m, smooth family: the refined LP (the default)"),
    (r"smooth_minimum_time/refined:0", "minimum time, τ_max = 1 N m, smooth family: the grid LP on 32 intervals"),
    (r"BM_identify_40s", "`identify()`, a 40 s multisine record"),
    (r"BM_identify_40s_random_whole_record", "`identify()`, 40 s of white torque (the whole-record estimate)"),
    (r"BM_baseline_period_ffts", "baseline: the FFTs of the multisine's periods alone"),
    (r"BM_true", "`/bin/true`"),
    (r"BM_hello_world_c", "a C hello-world (`bench/hello_world_c.c`)"),
    (r"BM_hello_world", "a C++ hello-world"),
    (r"BM_flexarm_version", "`flexarm --version` (start-up and argument parsing)"),
    (r"BM_flexarm_plan_dev_null/(\d+)", "`flexarm plan -o /dev/null`, 2 s at {0} Hz: written in place, nothing stored"),
    (r"BM_flexarm_plan/(\d+)", "`flexarm plan -o FILE`, 2 s at {0} Hz"),
    (r"BM_run_cli_plan/(\d+)", "the same through `run_cli()` in this process, {0} Hz"),
    (r"BM_flexarm_identify", "`flexarm identify`, a 40 s, 1 kHz record (40000 rows of `t,tau,theta_c`)"),
]
PROBLEMS = {
    "min_peak_steps_2000": "minimum peak, T = 2 s at 1 kHz (2000 steps)",
    "min_time_steps_1kHz": "minimum time, τ_max = 1 N m, 1 kHz",
    "robust_min_time_1kHz": "robust minimum time (±15 %, V = 5 %), 1 kHz",
    "robust_min_time_200Hz": "robust minimum time (±15 %, V = 5 %), 200 Hz",
}
IMPLEMENTATIONS = {
    "smooth_family": "the smooth family as `compare` sets it (grid LP, 32 intervals)",
    "steps_family": "the steps family",
    "dense": "the dense LP",
    "dense_one_lp": "the dense LP with the band's whole grid, one LP at the steps family's answer",
}

# The README's speed table: (what, flexarm's rows, the baseline's label, the baseline's rows).
README_ROWS = [
    ("planning, n_e = 3 / 10 / 20, the end check included",
     ["bench_planner:plan_flexarm/3", "bench_planner:plan_flexarm/10", "bench_planner:plan_flexarm/20"],
     "naive set-up (it defers its work, and its answers, to every sample)",
     ["bench_planner:plan_naive/3", "bench_planner:plan_naive/10", "bench_planner:plan_naive/20"]),
    ("one full sample (τ, τ', y, θ, θ_c, y_t, δ with rates and accelerations), n_e = 3, fixed / run-time n_e",
     ["bench_planner:evaluate_full_sample/fixed_modes:3", "bench_planner:evaluate_full_sample/dynamic_modes:3"],
     "", []),
    ("`control_reference` (τ_d, θ_c,d, θ̇_c,d for eq. (15)), n_e = 3",
     ["bench_planner:evaluate_control_reference/modes:3"], "", []),
    ("torque only, n_e = 3", ["bench_planner:evaluate_torque_only/modes:3"],
     "naive LU-of-Q per sample", ["bench_planner:evaluate_torque_naive/modes:3"]),
    ("a whole 2 s profile at 1 kHz / 10 kHz, full samples",
     ["bench_planner:whole_profile_flexarm/1000", "bench_planner:whole_profile_flexarm/10000"],
     "naive torque only", ["bench_planner:whole_profile_naive/1000", "bench_planner:whole_profile_naive/10000"]),
]

SCALE = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
STANDARD_KEYS = {"name", "family_index", "per_family_instance_index", "run_name", "run_type", "repetitions",
                 "repetition_index", "threads", "iterations", "real_time", "cpu_time", "time_unit", "error_occurred",
                 "error_message", "label", "aggregate_name", "aggregate_unit", "skipped"}


def display_name(run_name):
    """The name as --benchmark_filter finds it, without the suffixes of Google Benchmark's options (/real_time)."""
    return re.sub(r"(/(iterations:\d+|repeats:\d+|threads:\d+|real_time|manual_time))+$", "", run_name)


def anchor(name):
    """A row's link target: its name in lower case, each run of other characters a dash (plan_flexarm/3 ->
    plan_flexarm-3). Benchmark names are unique across the programs."""
    return re.sub(r"[^a-z0-9_]+", "-", name.lower()).strip("-")


def describe(name):
    """What the benchmark measures, from DESCRIPTIONS: {i} is the i-th group, {i:kind} that group read as a kind."""
    kinds = {"tenths": lambda v: f"{int(v) / 10:g}", "left": lambda v: f"{2 - int(v) / 10:g}",
             "problem": lambda v: PROBLEMS.get(v, v), "implementation": lambda v: IMPLEMENTATIONS.get(v, v)}
    for pattern, template in DESCRIPTIONS:
        match = re.fullmatch(pattern, name)
        if match:
            return re.sub(r"\{(\d+)(?::(\w+))?\}",
                          lambda f: kinds.get(f.group(2), str)(match.group(int(f.group(1)) + 1)), template)
    return ""


def format_time(value):
    """A time [s] in the unit that puts it in [1, 1000), to three significant digits."""
    unit, scale = next(((u, k) for u, k in (("ns", 1e-9), ("µs", 1e-6), ("ms", 1e-3)) if value < 1000 * k), ("s", 1))
    scaled = value / scale
    return f"{scaled:.{2 if scaled < 10 else 1 if scaled < 100 else 0}f} {unit}"


def format_number(value):
    return str(int(value)) if float(value).is_integer() and abs(value) < 1e9 else f"{value:.4g}"


def summarize(report):
    """One row a benchmark, in the program's order, from the iteration runs of its repetitions."""
    rows = {}
    for run in report.get("benchmarks", []):
        if run.get("run_type", "iteration") == "iteration":
            rows.setdefault(display_name(run["run_name"]), []).append(run)
    result = []
    for name, runs in rows.items():
        good = [run for run in runs if not (run.get("error_occurred") or run.get("skipped"))]
        failed = [run.get("error_message", "skipped") for run in runs if run not in good]
        row = {"name": name, "error": failed[0] if failed else ""}
        if good:
            cpu = [run["cpu_time"] * SCALE[run["time_unit"]] for run in good]
            row["cpu"] = statistics.median(cpu)
            row["wall"] = statistics.median(run["real_time"] * SCALE[run["time_unit"]] for run in good)
            row["spread"] = (max(cpu) - min(cpu)) / row["cpu"] if row["cpu"] > 0 else 0.0
            row["iterations"] = int(statistics.median(run["iterations"] for run in good))
            row["counters"] = {key: statistics.median(float(run[key]) for run in good if key in run)
                               for key, value in good[0].items()
                               if key not in STANDARD_KEYS and isinstance(value, (int, float))}
        result.append(row)
    return result


def machine(build):
    """CPU model, cores, compiler and flags: from /proc/cpuinfo and the build's CMake files."""
    cpuinfo = pathlib.Path("/proc/cpuinfo")
    models = re.findall(r"^model name\s*:\s*(.*)$", cpuinfo.read_text(), re.M) if cpuinfo.exists() else []
    cache_file = build / "CMakeCache.txt"
    cache = dict(re.findall(r"^([A-Za-z_]+):[A-Z]+=(.*)$", cache_file.read_text(), re.M)) if cache_file.exists() else {}
    compiler = "unknown compiler"
    for found in sorted(build.glob("CMakeFiles/*/CMakeCXXCompiler.cmake")):
        ident = re.findall(r'set\(CMAKE_CXX_COMPILER_(?:ID|VERSION) "([^"]*)"\)', found.read_text())
        compiler = " ".join(ident) if len(ident) == 2 else compiler
    build_type = cache.get("CMAKE_BUILD_TYPE", "")
    flags = " ".join(filter(None, [cache.get("CMAKE_CXX_FLAGS"), cache.get(f"CMAKE_CXX_FLAGS_{build_type.upper()}")]))
    return {"cpu": models[0] if models else "unknown CPU", "cores": os.cpu_count() or 0, "compiler": compiler,
            "build_type": build_type, "flags": flags}


def run_programs(build, repetitions, raw):
    raw.mkdir(parents=True, exist_ok=True)
    runs = {"started": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
            "load_start": os.getloadavg()[0], "machine": machine(build), "repetitions": repetitions, "programs": {}}
    for program, _, _ in PROGRAMS:
        executable = build / "bench" / program
        if not executable.exists():
            runs["programs"][program] = {"missing": True}
            continue
        print(f"benchmark_table.py: running {program}", file=sys.stderr, flush=True)
        done = subprocess.run([str(executable), "--benchmark_format=json", f"--benchmark_repetitions={repetitions}"],
                              cwd=ROOT, stdout=subprocess.PIPE, text=True)
        if done.returncode != 0:
            sys.exit(f"benchmark_table.py: {program} exited with status {done.returncode}")
        (raw / f"{program}.json").write_text(done.stdout)
        runs["programs"][program] = {"load": os.getloadavg()[0]}
    runs["load_end"] = os.getloadavg()[0]
    return runs


def reports(runs, raw):
    """(program, title, prose, load when it ended, its JSON report or None when it is not built), in page order."""
    for program, title, prose in PROGRAMS:
        info = runs["programs"].get(program, {"missing": True})
        report = None if info.get("missing") else json.loads((raw / f"{program}.json").read_text())
        yield program, title, prose, info.get("load"), report


def relative(path):
    return str(path.relative_to(ROOT)) if path.is_relative_to(ROOT) else str(path)


def render_page(build, runs, raw):
    m, n, command = runs["machine"], runs["repetitions"], runs["command"]
    context = next((report.get("context", {}) for *_, report in reports(runs, raw) if report), {})
    clock = f", {context['mhz_per_cpu']} MHz as Google Benchmark reads it" if "mhz_per_cpu" in context else ""
    march = "" if "-march" in m["flags"] else " (no `-march`)"
    library = (f"; the Google Benchmark library is a {context['library_build_type']} build"
               if "library_build_type" in context else "")
    lines = [
        "# Benchmarks", "",
        f"<!-- Generated by scripts/benchmark_table.py: do not edit by hand; rerun `{command}`. -->", "",
        f"Generated by `{command}` on {runs['started']}, from one run of each Google Benchmark program in "
        f"[bench/](../bench/) (`{relative(build)}/bench/PROGRAM --benchmark_format=json "
        f"--benchmark_repetitions={n}`): the page is the script's output, never edited by hand. The README's "
        "[speed table](../README.md#speed) quotes rows of this run; the other pages link here.", "",
        f"- Machine: {m['cpu']} (`/proc/cpuinfo`), {m['cores']} cores{clock}, shared with other jobs: load "
        f"average {runs['load_start']:.1f} at the start, {runs['load_end']:.1f} at the end.",
        f"- Compiler: {m['compiler']}, `CMAKE_BUILD_TYPE={m['build_type']}`, flags `{m['flags']}`{march}{library}.",
        f"- Each row: the median over {n} repetitions of the CPU time and the wall time per iteration, the spread of "
        "the CPU times ((max − min) / median), the iterations a repetition ran and the benchmark's counters "
        "(medians). Each program compares flexarm's code with a baseline in the same run; a row's name is its "
        "`--benchmark_filter`.", ""]
    for program, title, prose, load, report in reports(runs, raw):
        lines += [f"## {title}", "", f"`{relative(build)}/bench/{program}`: {prose}", ""]
        if report is None:
            lines += [f"`{program}` is not built in this build (it needs an optional part of the project).", ""]
            continue
        lines += [f"The load average (one minute) when it ended: {load:.1f}.", "",
                  "| benchmark | what | CPU | wall | spread | iterations | counters |",
                  "| --- | --- | --- | --- | --- | --- | --- |"]
        for row in summarize(report):
            cells = [f'<a id="{anchor(row["name"])}"></a>`{row["name"]}`', describe(row["name"])]
            if "cpu" not in row:
                cells += ["—", "—", "—", "—", f"not run: {row['error']}"]
            else:
                cells += [format_time(row["cpu"]), format_time(row["wall"]), f"{100 * row['spread']:.0f} %",
                          str(row["iterations"]),
                          ", ".join(f"`{key}` {format_number(value)}" for key, value in row["counters"].items())]
            lines.append("| " + " | ".join(cell.replace("|", "\\|") for cell in cells) + " |")
        lines.append("")
    return "\n".join(lines) + "\n"


def render_readme_table(runs, raw):
    rows = {f"{program}:{row['name']}": row for program, *_, report in reports(runs, raw) if report
            for row in summarize(report)}

    def cells(keys):
        missing = [key for key in keys if "cpu" not in rows.get(key, {})]
        if missing:
            sys.exit(f"benchmark_table.py: the README's rows {missing} are not in this run")
        return " / ".join(f"[{format_time(rows[key]['cpu'])}](docs/benchmarks.md#{anchor(rows[key]['name'])})"
                          for key in keys)

    m = runs["machine"]
    lines = [README_BEGIN, "",
             f"CPU time, medians of {runs['repetitions']}, from the run of [docs/benchmarks.md](docs/benchmarks.md) "
             f"({runs['started']}; {m['cpu']}, {m['cores']} cores, {m['compiler']}, `{m['flags']}`, load average "
             f"{runs['load_start']:.1f} to {runs['load_end']:.1f}), each linked to its row:", "",
             "| what | flexarm | baseline |", "|---|---|---|"]
    for what, ours, baseline_label, baseline in README_ROWS:
        lines.append(f"| {what} | {cells(ours)} | {f'{baseline_label}: {cells(baseline)}' if baseline else '—'} |")
    return "\n".join(lines + ["", README_END])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("build", nargs="?", default="build/release", help="the release build directory")
    parser.add_argument("--repetitions", type=int, default=3, help="repetitions of each benchmark (default 3)")
    parser.add_argument("--from-json", action="store_true",
                        help="render the run kept in BUILD_DIR/benchmark-json/ again, running nothing")
    parser.add_argument("--no-readme", action="store_true", help="leave README.md's speed table alone")
    args = parser.parse_args()
    build = (ROOT / args.build).resolve()  # an absolute BUILD_DIR stays itself
    raw = build / "benchmark-json"
    if args.from_json:
        runs = json.loads((raw / "run.json").read_text())
    else:
        runs = run_programs(build, args.repetitions, raw)
        runs["command"] = " ".join(["python3", "scripts/benchmark_table.py"] + [shlex.quote(a) for a in sys.argv[1:]])
        (raw / "run.json").write_text(json.dumps(runs, indent=1))
    PAGE.write_text(render_page(build, runs, raw))
    print(f"benchmark_table.py: wrote {relative(PAGE)}", file=sys.stderr)
    if not args.no_readme:
        text = README.read_text()
        begin, end = text.find(README_BEGIN), text.find(README_END)
        if begin < 0 or end < begin:
            sys.exit("benchmark_table.py: README.md has no speed-table markers")
        README.write_text(text[:begin] + render_readme_table(runs, raw) + text[end + len(README_END):])
        print("benchmark_table.py: wrote README.md's speed table", file=sys.stderr)


if __name__ == "__main__":
    main()
