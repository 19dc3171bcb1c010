#include "muppm/solvers/run_case.hpp"

#include <fmt/format.h>
#ifdef _OPENMP
#include <omp.h>
#endif
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <functional>
#include <limits>
#include <optional>
#include <set>

#include "muppm/analysis/crack_metrics.hpp"
#include "muppm/analysis/crack_pressures.hpp"
#include "muppm/analysis/injection_monitor.hpp"
#include "muppm/core/archive.hpp"
#include "muppm/discretization/decomposition.hpp"
#include "muppm/io/atomic_file.hpp"
#include "muppm/io/checkpoint.hpp"
#include "muppm/io/series_table.hpp"
#include "muppm/io/snapshot.hpp"
#include "muppm/io/vtu_writer.hpp"
#include "muppm/parallel/processes.hpp"
#include "muppm/solvers/simulation.hpp"

namespace muppm {

namespace {

using Clock = std::chrono::steady_clock;

const char* bulk_solver_name(FluidNumerics::BulkSolver solver) {
  switch (solver) {
    case FluidNumerics::BulkSolver::iterative:
      return "BiCGSTAB with an incomplete LU";
    case FluidNumerics::BulkSolver::petsc:
      return "PETSc's KSP over the processes";
    case FluidNumerics::BulkSolver::direct:
      break;
  }
  return "sparse LU";
}

// The case's injection as the monitor takes it (the case must have one): each symmetry face through
// the injection point halves the fracture the model holds.
InjectionSite injection_site(const Case& c) {
  InjectionSite site;
  site.at = c.injection->at;
  site.rate = c.injection->rate.get();
  for (const auto& b : c.boundaries) {
    if (!b.symmetry) continue;
    const double face = b.face.side < 0 ? c.box.min[b.face.axis] : c.box.max[b.face.axis];
    if (std::abs(site.at[b.face.axis] - face) < 1e-9 * (1.0 + std::abs(face))) site.mirrored[b.face.axis] = true;
  }
  if (!c.fracture.precracks.empty()) site.crack = c.fracture.precracks.front();
  site.fracture.youngs_modulus = c.material.youngs();
  site.fracture.poissons_ratio = c.material.poisson();
  site.fracture.viscosity = c.fluid.water.viscosity;
  site.fracture.fracture_energy = c.fracture.energy_release_rate;
  return site;
}

int max_threads() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

// SIGINT / SIGTERM during a run: the handler only notes the signal; the time loop stops after
// the step it is in, keeps what it has and says where it stopped (run.log, stderr).
volatile std::sig_atomic_t interrupt_signal = 0;
extern "C" void note_interrupt(int signal) { interrupt_signal = signal; }

class InterruptHandlers {
 public:
  InterruptHandlers() {
    interrupt_signal = 0;
    previous_int_ = std::signal(SIGINT, note_interrupt);
    previous_term_ = std::signal(SIGTERM, note_interrupt);
  }
  ~InterruptHandlers() {
    std::signal(SIGINT, previous_int_);
    std::signal(SIGTERM, previous_term_);
  }
  InterruptHandlers(const InterruptHandlers&) = delete;
  InterruptHandlers& operator=(const InterruptHandlers&) = delete;

 private:
  void (*previous_int_)(int) = SIG_DFL;
  void (*previous_term_)(int) = SIG_DFL;
};

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The process's peak resident memory so far (getrusage: kB on Linux).
double peak_resident_bytes() {
  rusage usage{};
  return getrusage(RUSAGE_SELF, &usage) == 0 ? 1024.0 * static_cast<double>(usage.ru_maxrss) : 0.0;
}

// A progress line on stderr, at most once a second (carriage return on a terminal).
class Progress {
 public:
  Progress(bool enabled, long total) : enabled_(enabled), total_(total), tty_(::isatty(2)) {}
  void update(long step, double t, bool force = false) {
    if (!enabled_) return;
    const double elapsed = seconds_since(start_);
    if (!force && elapsed - last_ < (tty_ ? 1.0 : 5.0)) return;
    last_ = elapsed;
    const double rate = step / std::max(elapsed, 1e-9);
    const double eta = rate > 0 ? (total_ - step) / rate : 0.0;
    // A large case makes less than a step a second: two digits then, not "0 steps/s".
    const std::string shown = rate >= 10.0 ? fmt::format("{:.0f}", rate) : fmt::format("{:.2g}", rate);
    fmt::print(stderr, "{}step {}/{} ({:.0f}%)  t = {:.4e} s  {} steps/s  ETA {:.1f} s{}", tty_ ? "\r" : "", step, total_,
               100.0 * step / total_, t, shown, eta, tty_ ? "   " : "\n");
    std::fflush(stderr);
  }
  void finish() {
    if (enabled_ && tty_) fmt::print(stderr, "\n");
  }

 private:
  bool enabled_;
  long total_;
  bool tty_;
  Clock::time_point start_ = Clock::now();
  double last_ = -1e9;
};

// Snapshot every N steps, at the first step reaching each listed time, and at the last step.
class SnapshotSchedule {
 public:
  SnapshotSchedule(const OutputSpec& o, long total, double dt) : every_(o.every), total_(total), dt_(dt), times_(o.times) {
    std::sort(times_.begin(), times_.end());
  }
  // A restart at time t: the listed times up to t were met before it.
  void skip_to(double t) {
    while (next_ < times_.size() && t >= times_[next_] - 1e-6 * dt_) ++next_;
  }
  bool due(long step, double t) {
    bool hit = step == 0 || step == total_ || (every_ > 0 && step % every_ == 0);
    while (next_ < times_.size() && t >= times_[next_] - 1e-6 * dt_) {
      hit = true;
      ++next_;
    }
    return hit;
  }

 private:
  long every_, total_;
  double dt_;
  std::vector<double> times_;
  std::size_t next_ = 0;
};

template <int Dim>
class Runner {
 public:
  Runner(const Case& c, const RunOptions& o) : case_(c), options_(o), sim_(c), dir_(o.out_dir) {
    if (sim_.fluid()) {
      for (const auto& probe : c.output.probes) probe_points_.push_back(nearest_body_point(probe.position));
      if (sim_.fluid()->injecting()) injection_.emplace(injection_site(c), sim_.cloud());
    }
    define_series();
  }

  RunSummary run() {
    InterruptHandlers interrupts;     // before run.log exists: a signal after it is always noted
    if (options_.restart) restore();  // before anything is written: a bad checkpoint leaves the directory as it was
    on_root([&] { std::filesystem::create_directories(std::filesystem::path(dir_) / "fields"); });
    processes::wait_for_all();  // the others write snapshot pieces there
    write_resolved_case();
    const long first = sim_.steps_done() + 1, total = sim_.total_steps();
    SnapshotSchedule schedule(case_.output, total, sim_.dt());
    Progress progress(options_.progress && writes_, total);
    options_.restart ? resume(schedule) : begin(schedule);
    const auto t0 = Clock::now();
    last_checkpoint_ = t0;
    const long broken_at_start = sim_.broken_bonds();
    long last = total;
    for (long k = first; k <= total; ++k) {
      // Every process stops after the same step (a signal may reach them at different ones).
      if (const int signal = processes::largest(interrupt_signal); signal != 0) stop_interrupted(progress, signal);
      const bool series_step = k % case_.output.series_every == 0 || k == total;
      const bool snap = schedule.due(k, k * sim_.dt());
      try {
        sim_.step(series_step || snap);
      } catch (const InstabilityError& e) {  // e.g. the pore pressure lost finiteness: keep what we have
        log_.push_back(fmt::format("UNSTABLE at step {} (t = {:.6g} s): {}", k, sim_.time(), e.what()));
        keep_last_state("unstable");
        throw;
      }
      const bool stops = case_.time.stop_at_breakage && sim_.broken_bonds() > broken_at_start;
      if (stops && !(series_step || snap)) sim_.refresh(true);  // the energies of the step it stops at
      if (series_step || snap || stops) {
        const Energies e = sim_.energies();
        record(e);
        check_stability(e);
      }
      if (snap || stops) snapshot();
      if (stops) {
        log_.push_back(fmt::format("stopped after step {} (t = {:.6g} s): it broke the first bond{} (time.stop_at_breakage)", k,
                                   sim_.time(), first > 1 ? " since the restart" : ""));
        last = k;
        break;
      }
      if (k < total && checkpoint_due(k)) write_checkpoint_now();
      if (k == options_.interrupt_after) std::raise(SIGINT);
      progress.update(k, sim_.time());
    }
    progress.update(last, sim_.time(), true);
    progress.finish();
    const RunSummary summary = summarise(last - first + 1, seconds_since(t0));
    log_.push_back("finished");
    write_log();
    write_series();
    return summary;
  }

 private:
  Index nearest_body_point(const Triple& x) const {
    Index best = 0;
    double best_d2 = std::numeric_limits<double>::infinity();
    for (Index i = 0; i < sim_.cloud().size(); ++i) {
      if (!sim_.cloud().in_body(i)) continue;
      double d2 = 0.0;
      for (int a = 0; a < Dim; ++a) d2 += (sim_.cloud().position[i][a] - x[a]) * (sim_.cloud().position[i][a] - x[a]);
      if (d2 < best_d2) best_d2 = d2, best = i;
    }
    return best;
  }

  std::string resolved_case_text() const { return resolved_case_yaml(case_); }
  void write_resolved_case() { put("case.yaml", resolved_case_file_text(case_)); }
  // A file of the run directory, written whole; by the first process only (all hold the same state).
  void put(const std::string& name, std::string_view text) const {
    on_root([&] { write_file_atomic(dir_ + "/" + name, text); });
  }
  // What the first process alone does (the run directory's files). With several processes an error
  // there ends the run at once: the others would wait for the first at the next exchange.
  template <class Work>
  void on_root(Work&& work) const {
    if (!writes_) return;
    if (processes::count() == 1) return work();
    try {
      work();
    } catch (const std::exception& e) {
      fmt::print(stderr, "muppm: {}\n", e.what());
      processes::abort(2);
    }
  }

  // Checkpoint and restart (docs/restart.md): the solver's state and what the outputs remember
  // (the log, the series rows, the snapshots written, the tip history, the crack profile).
 public:
  template <class Archive>
  void checkpoint(Archive& ar) {
    ar("solver", sim_), ar("log", log_), ar("series", series_.rows()), ar("snapshots", snapshots_);
    ar("initial_energy", initial_energy_), ar("initial_stored", initial_stored_), ar("max_scale", max_scale_);
    ar("tip_history", tip_history_), ar("crack_profile", profile_);
  }

 private:
  // Every process decides alike (the first's clock decides for the minutes): the checkpoint shares
  // the bond work.
  bool checkpoint_due(long step) const {
    const CheckpointSpec& every = case_.output.checkpoint;
    const bool minutes = every.minutes > 0.0 && seconds_since(last_checkpoint_) >= 60.0 * every.minutes;
    return (every.every > 0 && step % every.every == 0) || processes::largest(minutes && writes_ ? 1 : 0) != 0;
  }
  void write_checkpoint_now() {
    sim_.share_whole_state();  // the checkpoint holds every point's and every bond's
    const auto visit = [&](ArchiveWriter& ar) { checkpoint(ar); };
    if (writes_) {
      on_root([&] { write_checkpoint(checkpoint_path(dir_), resolved_case_text(), visit); });
    } else {  // the visit gathers the bonds of processes that hold their own only: every process takes part
      ArchiveWriter ignored([](std::string_view) {});
      visit(ignored);
      ignored.flush();
    }
    last_checkpoint_ = Clock::now();
  }
  // Reads the checkpoint into the solver and the outputs' memory; throws Error (nothing written
  // yet) on a bad checkpoint or a case changed in a key that sets the state.
  void restore() {
    const std::string path = checkpoint_path(dir_);
    const Checkpoint saved = read_checkpoint(path);
    if (const std::string change = changed_case_key(saved.case_text, resolved_case_text()); !change.empty())
      throw Error(
          fmt::format("cannot restart from '{}': the case changed in a key that sets the state ({}); a restart may "
                      "change only time.end and output's schedule and fields",
                      path, change));
    ArchiveReader ar = state_reader(saved);
    checkpoint(ar);
    if (!ar.done()) throw Error(fmt::format("{}: bytes left after the run's state (not written by this muppm)", path));
    sim_.continue_to(case_.time.end);
  }
  // After a restart: the snapshots the interrupted run wrote after its checkpoint (the last
  // state at an interruption) go, and the files that list the outputs are those of the checkpoint.
  void remove_files_after_checkpoint() {
    on_root([&] {
      std::set<std::string> kept;
      for (const auto& [t, name] : snapshots_) kept.insert(std::filesystem::path(name).stem().string());
      for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(dir_) / "fields")) {
        const std::string name = entry.path().filename().string();
        // A snapshot's files: STEM.vtu, or STEM.pvtu and its pieces STEM.pR.vtu.
        const std::string stem = name.substr(0, name.find('.'));
        if (name.rfind("step_", 0) == 0 && !kept.count(stem)) std::filesystem::remove(entry.path());
      }
    });
    processes::wait_for_all();  // before any process writes a piece of the next snapshot
    put("fields.pvd", pvd_document(snapshots_));
    if (sim_.fracture_enabled()) write_crack_profile_file();
  }

  // run.log's description of the run: the skeleton and its step, the water, the quasi-static mode.
  void describe() {
    describe_skeleton();
    if (const auto* fluid = sim_.fluid()) describe_fluid(*fluid);
    describe_step();
    describe_quasi_static();
  }

  // The stage lists the run's steps take (step_plan.hpp).
  void describe_step() {
    log_.push_back("step: " + stage_order(sim_.plan().step));
    if (!sim_.plan().relaxation.stages.empty()) log_.push_back("relaxation pseudo-step: " + stage_order(sim_.plan().relaxation));
  }

  // A distributed run: how the bond passes are split (run.log).
  void describe_processes(const PointExchange& exchange) {
    const auto [fewest, most] = std::minmax_element(exchange.point_counts().begin(), exchange.point_counts().end());
    log_.push_back(
        fmt::format("processes {} (MPI): the bond passes split by recursive bisection, {}-{} points "
                    "each; every process holds every point's state and {}, the first writes the files",
                    exchange.processes(), *fewest, *most,
                    exchange.own_families_only() ? "the bonds of its own points and ghosts only" : "every bond"));
    log_.push_back(
        fmt::format("bonds held by the first process: {} of the body's {}", sim_.family().bonds(), sim_.total_bonds()));
  }

  void describe_skeleton() {
    const auto& m = case_.material;
    const auto& st = sim_.stable_step();
    const auto& stab = sim_.stabilization();
    Index body = 0;
    for (Index i = 0; i < sim_.cloud().size(); ++i) body += sim_.cloud().in_body(i) ? 1 : 0;
    log_.push_back(fmt::format("muppm {} run of {}", MUPPM_VERSION, case_.file));
    log_.push_back(fmt::format("dimension {}; threads {}", Dim, max_threads()));
    if (const PointExchange* exchange = sim_.exchange()) describe_processes(*exchange);
    log_.push_back(fmt::format("points: {} ({} body, {} in boundary layers of {} rows)", sim_.cloud().size(), body,
                               sim_.cloud().size() - body, case_.layer_rows()));
    log_.push_back(fmt::format("spacing {:.6g} m; horizon {:.6g} m ({:.4g} spacings){}", case_.spacing, case_.horizon,
                               case_.horizon / case_.spacing,
                               Dim == 2 ? fmt::format("; thickness {:.6g} m", case_.thickness) : ""));
    log_.push_back(fmt::format("bonds: {} directed ({:.1f} per point)", sim_.total_bonds(),
                               double(sim_.total_bonds()) / sim_.cloud().size()));
    log_.push_back(
        fmt::format("material {}: lambda {:.6g} Pa, mu {:.6g} Pa (E {:.6g} Pa, nu {:.4g}), mu_c {:.6g} Pa, l {:.6g} m, G {:.4g}",
                    m.model, m.lambda, m.shear, m.youngs(), m.poisson(), m.cosserat_shear, m.cosserat_length, m.stabilization));
    log_.push_back(fmt::format("density (1-phi) rho_s = {:.6g} kg/m^3; micro-inertia {:.6g} kg/m (l_I = {:.6g} m)",
                               m.dry_density(), m.micro_inertia(), m.micro_inertia_length));
    log_.push_back(fmt::format("stabilization micromoduli: c_u {:.6g}, c_theta {:.6g}", stab.c_u, stab.c_theta));
    const double cp = std::sqrt(m.p_wave_modulus() / m.dry_density()), cs = m.shear_wave_speed();
    log_.push_back(fmt::format("wave speeds: P {:.6g} m/s, S {:.6g} m/s, Rayleigh {:.6g} m/s", cp, cs, rayleigh_speed(cp, cs)));
    if (sim_.fracture_enabled())
      log_.push_back(fmt::format("fracture: G_cr {:.6g} J/m^2, W_cr {:.6g} J/m^6, D_cr {:.4g}; {} bonds cut by {} pre-crack(s)",
                                 case_.fracture.energy_release_rate, sim_.fracture_params().critical_work,
                                 case_.fracture.critical_damage, sim_.broken_bonds(), case_.fracture.precracks.size()));
    log_.push_back(fmt::format("stable step (Silling-Askari): translation {:.6g} s (point {}), rotation {:.6g} s (point {})",
                               st.translation, st.translation_point, st.rotation, st.rotation_point));
    log_.push_back(fmt::format(
        "time step {:.6g} s ({}; {:.3f} of the stable limit), {} steps to t = {:.6g} s", sim_.dt(),
        case_.time.step ? "given, evened to land on time.end" : fmt::format("automatic, safety {}", case_.time.safety),
        sim_.dt() / st.value(), sim_.total_steps(), case_.time.end));
  }

  void describe_fluid(const PoreFluid<Dim>& fluid) {
    const auto& fl = case_.fluid;
    const FluidNumerics& num = case_.fluid_numerics;
    log_.push_back(fmt::format(
        "{}: rho_w {:.6g} kg/m^3, mu_w {:.6g} Pa s, K_w {:.6g} Pa; {} {:.6g} {} "
        "(saturated mobility {:.6g} m^2/(Pa s)); retention {}{}; order {}",
        fl.bulk_water ? "pore water" : "fracture water only", fl.water.density, fl.water.viscosity, fl.water.bulk_modulus,
        fl.permeability.kind == PermeabilitySpec::Kind::intrinsic ? "permeability" : "hydraulic conductivity",
        fl.permeability.value, fl.permeability.kind == PermeabilitySpec::Kind::intrinsic ? "m^2" : "m/s",
        fl.permeability.mobility(fl.water), fl.retention.model_name(),
        fl.retention.saturated() ? ""
                                 : fmt::format(" (s_a {:.6g} Pa, n {:.4g}, m {:.4g})", fl.retention.air_entry_pressure,
                                               fl.retention.n, fl.retention.m),
        num.fluid_first ? "fluid_first" : "solid_first"));
    if (injection_ && case_.fracture.enabled) log_.push_back(injection_->describe(fluid.injection_points().size()));
    const auto limits = fluid.stable_steps(sim_.mesh());
    if (!fl.bulk_water)
      log_.push_back(
          "bulk pressure: none (bulk_water: false: a dry skeleton, only the fracture spaces carry water, no leak-off)");
    else if (num.bulk_implicit)
      log_.push_back(fmt::format("bulk pressure: implicit (backward Euler, one sparse solve per coupling step, {})",
                                 bulk_solver_name(num.bulk_solver)));
    else
      log_.push_back(
          fmt::format("bulk pressure: explicit (forward Euler), stable step at t = 0 {:.6g} s; sub-stepped at {} of "
                      "it, the count chosen every coupling step",
                      limits.bulk, num.safety));
    if (case_.crack_pressure)
      log_.push_back("fracture spaces: the pressure prescribed (fluid.crack_pressure), no fracture flow");
    else if (sim_.fracture_enabled() && num.fracture_implicit)
      log_.push_back("fracture spaces: implicit (backward Euler, Newton to convergence, one solve per bulk step)");
    else if (sim_.fracture_enabled())
      log_.push_back(
          fmt::format("fracture spaces: explicit (forward Euler), stable step at t = 0 {:.6g} s; sub-stepped at {} "
                      "of it inside each bulk step",
                      limits.fracture, num.safety));
  }

  void describe_quasi_static() {
    const auto& st = sim_.stable_step();
    if (case_.time.quasi_static) {
      log_.push_back(
          fmt::format("quasi-static solid: masses and micro-inertias x {:.6g} (the step is {:.3f} of the scaled stable "
                      "limit); damping {}",
                      sim_.quasi_static().mass_scale(), sim_.dt() / (st.value() * std::sqrt(sim_.quasi_static().mass_scale())),
                      case_.time.damping >= 0.0 ? fmt::format("{:.6g} 1/s", case_.time.damping)
                                                : std::string("adaptive (Kilic-Madenci), from the last step's stiffness")));
      log_.push_back(scaled_crossing());
    } else if (sim_.dt() > st.value()) {
      log_.push_back("WARNING: time.override_stable_limit lets the step exceed the stable limit; the run may go unstable");
    }
  }

  // The scaled body follows its load only where the load changes slowly against the time a scaled
  // shear wave takes to cross it (docs/hydraulic-fracture.md, "Quasi-static solid"): the mass
  // scaling s slows the waves by s^1/2, and the scaling grows as the step squared.
  std::string scaled_crossing() const {
    double extent = 0.0;
    for (int a = 0; a < Dim; ++a) extent = std::max(extent, case_.box.max[a] - case_.box.min[a]);
    const double speed = case_.material.shear_wave_speed() / std::sqrt(sim_.quasi_static().mass_scale());
    const double crossing = extent / speed;
    return fmt::format(
        "quasi-static solid: the scaled S wave ({:.4g} m/s) crosses the body's largest extent ({:.6g} m) in {:.4g} s "
        "({:.0f} steps): the solid lags any load that changes faster (a shorter time.step shortens it in proportion)",
        speed, extent, crossing, crossing / sim_.dt());
  }

  // The time loop's figures (steps, rate, memory) and the solvers' counters, into run.log.
  RunSummary summarise(long steps, double loop_seconds) {
    RunSummary summary;
    summary.steps = steps;
    summary.loop_seconds = loop_seconds;
    summary.points = static_cast<std::size_t>(sim_.cloud().size());
    summary.bonds = sim_.total_bonds();
    summary.bond_steps_per_second = summary.bonds * static_cast<double>(summary.steps) / std::max(summary.loop_seconds, 1e-12);
    log_.push_back(fmt::format("time loop: {} steps in {:.3f} s ({:.1f} steps/s)", summary.steps, summary.loop_seconds,
                               summary.steps / std::max(summary.loop_seconds, 1e-12)));
    log_.push_back(
        fmt::format("bond-steps per second: {:.4e} ({} directed bonds)", summary.bond_steps_per_second, summary.bonds));
    summary.peak_memory_bytes = peak_resident_bytes();
    const bool several = processes::count() > 1;  // then the largest process's, in whole MiB
    const double peak = several
                            ? 1048576.0 * processes::largest(static_cast<int>(std::ceil(summary.peak_memory_bytes / 1048576.0)))
                            : summary.peak_memory_bytes;
    log_.push_back(fmt::format("peak memory{}: {:.1f} MiB ({:.1f} B per directed bond, points and output included)",
                               several ? fmt::format(" of the largest of the {} processes", processes::count()) : "",
                               peak / 1048576.0, peak / std::max<double>(1.0, static_cast<double>(summary.bonds))));
    if (const auto* fluid = sim_.fluid(); fluid && explicit_fluid_steps())
      log_.push_back(
          fmt::format("fluid: at most {} explicit sub-steps per coupling step (last step {}; stable fluid step then {:.6g} s)",
                      fluid->max_substeps(), fluid->last_substeps(), fluid->last_stable_step()));
    if (const auto* fluid = sim_.fluid(); fluid && case_.fluid_numerics.fracture_implicit && fluid->fracture_iterations() > 0)
      log_.push_back(
          fmt::format("implicit fracture flow: {} Newton iterations in all ({} factorisations, {} residuals with the line "
                      "searches'), at most {} in one step",
                      fluid->fracture_iterations(), fluid->fracture_factorizations(), fluid->fracture_evaluations(),
                      fluid->max_fracture_iterations()));
    if (const auto* fluid = sim_.fluid(); fluid && fluid->bulk_system().solves > 0) {
      const BulkSystem& bulk = fluid->bulk_system();
      log_.push_back(fmt::format("implicit bulk flow: {} {} solves, {} iterations in all, at most {} in one solve",
                                 bulk.distributed_solver ? "PETSc " + bulk.distributed_solver->method() : "BiCGSTAB", bulk.solves,
                                 bulk.iterations, bulk.most_iterations));
    }
    if (case_.time.quasi_static && sim_.fracture_enabled())
      log_.push_back(
          fmt::format("quasi-static breakage: {} relaxation pseudo-steps in all, at most {} after one step; "
                      "{} step(s) still breaking bonds after {}",
                      sim_.quasi_static().relaxation_steps(), sim_.quasi_static().max_relaxation_in_step(),
                      sim_.quasi_static().relaxation_capped(), QuasiStatic<Dim>::max_relaxation));
    return summary;
  }

  // A new run: run.log's description, the first series row and snapshot.
  void begin(SnapshotSchedule& schedule) {
    describe();
    write_log();
    const Energies e0 = sim_.energies();
    initial_energy_ = e0.kinetic + e0.strain;
    initial_stored_ = initial_energy_ + e0.water_energy;
    record(e0);
    if (schedule.due(0, 0.0)) snapshot();
  }
  // A restarted run (restore() has read the checkpoint): the outputs as they were at it.
  void resume(SnapshotSchedule& schedule) {
    schedule.skip_to(sim_.time());
    remove_files_after_checkpoint();
    log_.push_back(fmt::format("RESTARTED from {} at step {} (t = {:.6g} s); on to step {} (t = {:.6g} s)", checkpoint_path(dir_),
                               sim_.steps_done(), sim_.time(), sim_.total_steps(), case_.time.end));
    write_log();
    write_series();
  }

  // Whether the fluid takes explicit sub-steps at all (the bulk's, or the fracture spaces').
  bool explicit_fluid_steps() const {
    return !case_.fluid_numerics.bulk_implicit || (sim_.fracture_enabled() && !case_.fluid_numerics.fracture_implicit);
  }

  void write_log() {
    std::string text;
    for (const auto& line : log_) text += line + "\n";
    put("run.log", text);
  }

  // series.csv's columns (docs/case-format.md), in order: the skeleton's and the fracture's, the
  // water's, the injection's; each reads what record() measured for its row.
  void define_series() {
    define_skeleton_series();
    if (sim_.fluid()) define_fluid_series();
    if (injection_) define_injection_series();
  }
  void real_column(std::string name, std::function<double()> value) {
    series_.column(std::move(name), SeriesTable::Format::real, std::move(value));
  }
  void count_column(std::string name, std::function<double()> value) {
    series_.column(std::move(name), SeriesTable::Format::count, std::move(value));
  }

  void define_skeleton_series() {
    const Energies& e = energies_;
    real_column("time", [this] { return sim_.time(); });
    count_column("step", [this] { return static_cast<double>(sim_.steps_done()); });
    real_column("kinetic", [&e] { return e.kinetic; });
    real_column("kinetic_rotation", [&e] { return e.kinetic_rotation; });
    real_column("strain", [&e] { return e.strain; });
    real_column("external_work", [&e] { return e.external_work; });
    real_column("energy_balance", [this, &e] { return e.kinetic + e.strain - e.external_work - initial_energy_; });
    real_column("dissipated", [&e] { return e.dissipated; });
    count_column("broken_bonds", [this] { return static_cast<double>(sim_.broken_bonds()); });
    if (!sim_.fracture_enabled()) return;
    const CrackMetrics& cm = last_cracks_;
    count_column("crack_tips", [&cm] { return static_cast<double>(cm.tips.size()); });
    count_column("branch_count", [&cm] { return static_cast<double>(cm.branch_count); });
    real_column("crack_length", [&cm] { return cm.length; });
    real_column("tip_x", [&cm] { return cm.lead_x; });
    real_column("tip_y", [&cm] { return cm.lead_y; });
    real_column("tip_speed", [this] { return tip_speed_; });
  }

  void define_fluid_series() {
    const auto* fluid = sim_.fluid();
    const Energies& e = energies_;
    count_column("fluid_substeps", [fluid] { return static_cast<double>(fluid->last_substeps()); });
    real_column("pore_work", [&e] { return e.pore_work; });
    real_column("water_energy", [&e] { return e.water_energy; });
    real_column("water_source_work", [&e] { return e.water_work; });
    if (sim_.fracture_enabled()) {
      const CrackPressures& cp = crack_pressures_;
      real_column("p_tips", [&cp] { return cp.tips; });
      real_column("p_crack_path", [&cp] { return cp.path; });
      real_column("p_far_field", [&cp] { return cp.far; });
    }
    for (std::size_t k = 0; k < probe_points_.size(); ++k) {
      const Index i = probe_points_[k];
      const std::string& name = case_.output.probes[k].name;
      real_column("p_" + name, [fluid, i] { return fluid->state().pressure[i]; });
      real_column("pf_" + name, [fluid, i] {
        const auto& f = fluid->state();
        return f.has_fracture[i] ? f.fracture_pressure[i] : std::numeric_limits<double>::quiet_NaN();
      });
    }
  }

  void define_injection_series() {
    const FractureWaterBudget& b = budget_;
    real_column("injected_volume", [&b] { return b.injected; });
    real_column("fracture_volume", [&b] { return b.fracture_volume; });
    real_column("compression_storage", [&b] { return b.compression_storage; });
    real_column("leaked_off", [&b] { return b.leaked_off; });
    real_column("boundary_outflow", [&b] { return b.boundary_outflow; });
    real_column("new_space_water", [&b] { return b.new_space_water; });
    real_column("water_balance_error", [&b] { return b.relative_error(); });
    real_column("crack_volume", [&b] { return b.crack_volume; });
    real_column("wellbore_width", [this] { return injection_->wellbore_width(sim_.state()); });
    if constexpr (Dim == 3) {
      const RadialFracture& r = radial_k_;
      real_column("crack_radius", [this] { return injection_->crack_radius(sim_.state()); });
      real_column("radial_k_radius", [&r] { return r.radius; });
      real_column("radial_k_width", [&r] { return r.centre_width; });
      real_column("radial_k_pressure", [&r] { return r.net_pressure; });
      real_column("radial_toughness", [this] { return injection_->radial_toughness(sim_.time()); });
      return;
    }
    const KgdFracture &k = kgd_k_, &m = kgd_m_;
    real_column("kgd_k_length", [&k] { return k.half_length; });
    real_column("kgd_k_width", [&k] { return k.wellbore_width; });
    real_column("kgd_k_pressure", [&k] { return k.net_pressure; });
    real_column("kgd_m_length", [&m] { return m.half_length; });
    real_column("kgd_m_width", [&m] { return m.wellbore_width; });
    real_column("kgd_m_pressure", [&m] { return m.net_pressure; });
  }

  // A series.csv row: what its columns read, measured once (energies, cracks, crack pressures, the
  // fracture water budget, the KGD vertices).
  void record(const Energies& e) {
    energies_ = e;
    if (sim_.fracture_enabled()) {
      last_cracks_ = measure_cracks(grid_, sim_.cloud(), sim_.state());
      // Tip speed: the leading tip's advance over the last few series rows.
      tip_history_.emplace_back(sim_.time(), last_cracks_.lead_x);
      if (tip_history_.size() > 6) tip_history_.erase(tip_history_.begin());
      const auto& [t0, x0] = tip_history_.front();
      tip_speed_ = sim_.time() > t0 ? (last_cracks_.lead_x - x0) / (sim_.time() - t0) : 0.0;
    }
    if (const auto* fluid = sim_.fluid()) {
      if (sim_.fracture_enabled())
        crack_pressures_ = measure_crack_pressures(sim_.cloud(), sim_.state().fractured, fluid->state().pressure,
                                                   last_cracks_.tips, case_.horizon);
      if (injection_) {
        budget_ = fluid->fracture_budget(sim_.mesh());
        kgd_k_ = injection_->toughness_vertex(sim_.time());
        kgd_m_ = injection_->viscosity_vertex(sim_.time());
        radial_k_ = injection_->radial_vertex(sim_.time());
      }
    }
    series_.record();
    max_scale_ = std::max(max_scale_, std::abs(initial_stored_) + std::abs(e.load_work) + e.water_work);
  }

  void write_series() { put("series.csv", series_.csv()); }

  void snapshot() {
    if (sim_.fracture_enabled()) sim_.update_fracture_output();
    const std::string stem = fmt::format("step_{:08d}", sim_.steps_done());
    const PointData points =
        snapshot_points(sim_.cloud(), sim_.state(), sim_.model(), case_.output.fields,
                        sim_.fluid() ? &sim_.fluid()->state() : nullptr, sim_.exchange() ? &sim_.exchange()->owned() : nullptr);
    const std::string name = sim_.exchange() ? write_pieces(stem, points) : "fields/" + stem + ".vtu";
    if (!sim_.exchange()) put(name, vtu_document(points));
    snapshots_.emplace_back(sim_.time(), name);
    put("fields.pvd", pvd_document(snapshots_));
    if (sim_.fracture_enabled()) write_crack_profile();
    write_series();
  }

  // A distributed run's snapshot: each process writes its own points (fields/STEM.pR.vtu), the
  // first the .pvtu that joins them; a failed write anywhere ends every process.
  std::string write_pieces(const std::string& stem, const PointData& points) {
    std::string failure;
    try {
      write_file_atomic(fmt::format("{}/fields/{}.p{}.vtu", dir_, stem, processes::rank()), vtu_document(points));
    } catch (const std::exception& e) {
      failure = e.what();
      if (!processes::root()) fmt::print(stderr, "muppm (process {}): {}\n", processes::rank(), failure);
    }
    if (processes::largest(failure.empty() ? 0 : 1) != 0)
      throw Error(failure.empty() ? "another process could not write its piece of the snapshot " + stem : failure);
    std::vector<std::string> pieces;
    for (int r = 0; r < processes::count(); ++r) pieces.push_back(fmt::format("{}.p{}.vtu", stem, r));
    const std::string name = "fields/" + stem + ".pvtu";
    put(name, pvtu_document(points, pieces));
    return name;
  }

  // Stopped by a signal between two steps: a series row and a snapshot of the state it stopped at,
  // and where and how to go on, in run.log and on stderr.
  [[noreturn]] void stop_interrupted(Progress& progress, int signal) {
    progress.finish();
    const char* name = signal == SIGTERM ? "SIGTERM" : "SIGINT";
    const std::string where = fmt::format("step {} of {} (t = {:.6g} s of {:.6g} s)", sim_.steps_done(), sim_.total_steps(),
                                          sim_.time(), case_.time.end);
    log_.push_back(fmt::format("INTERRUPTED by {} after {}", name, where));
    write_checkpoint_now();  // the state between two steps, before the last row below touches it
    log_.push_back(fmt::format("checkpoint written: {}", checkpoint_path(dir_)));
    sim_.refresh(true);  // the stored energy of the state it stopped at (a step without it may have run)
    record(sim_.energies());
    keep_last_state("last");
    throw InterruptedError(fmt::format("interrupted by {} after {}; the results so far are in {} (series.csv and the fields "
                                       "up to this step). To go on: muppm run {} --restart {}",
                                       name, where, dir_, case_.file, dir_),
                           signal);
  }

  // On an instability or an interruption: the log and series so far, and the fields of the state
  // it stopped at as a last snapshot (where a blow-up starts is what a user needs to see); a
  // snapshot that cannot be written (non-finite fields are written as they are) must not hide why
  // the run stopped. `which`: the step's name in run.log ("unstable", "last").
  void keep_last_state(const char* which) {
    write_log();
    write_series();
    try {
      snapshot();
      log_.push_back(fmt::format("the fields at the {} step are the last snapshot ({})", which, snapshots_.back().second));
      write_log();
    } catch (const std::exception&) {
    }
  }

  // The branch-count profile (bands met by each vertical line) at every snapshot; a snapshot step
  // always records a series row first, so last_cracks_ is this step's.
  void write_crack_profile() {
    for (const auto& [x, bands] : last_cracks_.profile) profile_ += fmt::format("{:.9e},{:.9e},{}\n", sim_.time(), x, bands);
    write_crack_profile_file();
  }
  void write_crack_profile_file() { put("crack_profile.csv", "time,x,bands\n" + profile_); }

  // The instability guard (formulation.md §8): a value of the state that is not finite, or the
  // stored energy (kinetic, strain and the bulk water's) far above all the energy ever put in
  // (the initial energy, the loads' work and the water's sources'). Without a source the coupled
  // energy can only fall (flow and breakage dissipate), so a run-away in any field shows here.
  // The energy of round-off: the body strained by 1e-9 everywhere (K V 1e-18). A run with nothing
  // put in yet (a load that starts later) stores about 1e-34 J of it, which is no instability.
  static double round_off_energy(const Case& c, const PointCloud<Dim>& cloud) {
    double volume = 0.0;
    for (Index i = 0; i < cloud.size(); ++i)
      if (cloud.in_body(i)) volume += cloud.volume[i];
    return 1e-18 * c.material.bulk_3d() * volume;
  }
  void check_stability(const Energies& e) {
    std::string why = sim_.find_non_finite();
    const double stored = e.kinetic + e.strain + e.water_energy;
    if (why.empty() && !(std::isfinite(stored) && std::isfinite(e.external_work))) why = "the energy is not finite (NaN or inf)";
    // A step's work is credited with its half-step velocities (WorkAccount), which are zero in the
    // first step of a run from rest: a load acting from t = 0 has put in nothing yet that the first
    // step's kinetic energy could be held to, so that step is not judged by its energy.
    const bool judged = sim_.steps_done() > 1 || max_scale_ > 0.0;
    if (why.empty() && judged && stored > 100.0 * max_scale_ + round_off_energy_) {
      const double parts[3] = {e.kinetic, e.strain, e.water_energy};
      const char* names[3] = {"kinetic", "strain", "the water's"};
      const int largest = static_cast<int>(std::max_element(parts, parts + 3) - parts);
      why = fmt::format(
          "the stored energy {:.4g} J (kinetic {:.4g}, strain {:.4g}, water {:.4g}; mostly {}) exceeds 100 x the "
          "energy put in ({:.4g} J: initial {:.4g}, loads {:.4g}, water's sources {:.4g}); {}",
          stored, e.kinetic, e.strain, e.water_energy, names[largest], max_scale_, initial_stored_, e.load_work, e.water_work,
          sim_.describe_extremes());
    }
    if (why.empty()) return;
    log_.push_back(fmt::format("UNSTABLE at step {} (t = {:.6g} s): {}", sim_.steps_done(), sim_.time(), why));
    keep_last_state("unstable");
    throw InstabilityError(fmt::format("run went unstable at step {} (t = {:.6g} s): {}; results so far are in {}",
                                       sim_.steps_done(), sim_.time(), why, dir_));
  }

  const bool writes_ = processes::root();  // the process that writes the run directory
  const Case& case_;
  const GridSpec grid_ = case_.grid();  // the crack metrics' cells
  RunOptions options_;
  Simulation<Dim> sim_;
  std::string dir_;
  std::vector<std::string> log_;
  SeriesTable series_;
  std::vector<std::pair<double, std::string>> snapshots_;
  double initial_energy_ = 0.0;  // kinetic + strain at t = 0 (the energy_balance column's reference)
  double initial_stored_ = 0.0;  // and the bulk water's energy (the instability guard's)
  double max_scale_ = 0.0;
  const double round_off_energy_ = round_off_energy(case_, sim_.cloud());  // the guard's floor
  std::vector<Index> probe_points_;
  std::optional<InjectionMonitor<Dim>> injection_;
  // What the series columns read, measured by record() for each row.
  Energies energies_;
  CrackMetrics last_cracks_;
  double tip_speed_ = 0.0;
  CrackPressures crack_pressures_;
  FractureWaterBudget budget_;
  KgdFracture kgd_k_, kgd_m_;
  RadialFracture radial_k_{};
  std::vector<std::pair<double, double>> tip_history_;
  std::string profile_;
  Clock::time_point last_checkpoint_ = Clock::now();
};

}  // namespace

RunSummary run_case(const Case& c, const RunOptions& options) {
#ifdef _OPENMP
  if (options.threads > 0) omp_set_num_threads(options.threads);
#endif
  if (c.dim == 2) return Runner<2>(c, options).run();
  return Runner<3>(c, options).run();
}

namespace {

template <int Dim>
std::string check_in(const Case& c, std::optional<int> ranks) {
  const Simulation<Dim> sim(c);
  return ranks ? describe_decomposition(decompose(sim.cloud(), c.horizon, *ranks)) : std::string();
}

}  // namespace

std::string check_case(const Case& c, std::optional<int> ranks) {
  return c.dim == 2 ? check_in<2>(c, ranks) : check_in<3>(c, ranks);
}

std::string resolved_case_yaml(const Case& c) {
  YAML::Emitter out;
  out << c.resolved;
  return out.c_str();
}

std::string resolved_case_file_text(const Case& c) {
  return std::string("# resolved case: every default filled in by muppm ") + MUPPM_VERSION + "\n" + resolved_case_yaml(c) + "\n";
}

}  // namespace muppm
