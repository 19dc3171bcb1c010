#include "muppm/loads/time_function.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace muppm {

std::map<std::string, TimeFunctionFactory>& time_function_registry() {
  static std::map<std::string, TimeFunctionFactory> registry;
  return registry;
}

bool register_time_function(const std::string& name, TimeFunctionFactory factory) {
  time_function_registry()[name] = std::move(factory);
  return true;
}

namespace {

class Constant final : public TimeFunction {
 public:
  explicit Constant(double v) : v_(v) {}
  double value(double) const override { return v_; }
  double rate(double) const override { return 0.0; }

 private:
  double v_;
};

// value = rate * t: an unbounded linear ramp.
class Ramp final : public TimeFunction {
 public:
  explicit Ramp(double r) : r_(r) {}
  double value(double t) const override { return r_ * std::max(t, 0.0); }
  double rate(double t) const override { return t >= 0.0 ? r_ : 0.0; }

 private:
  double r_;
};

// Linear from 0 to `value` over `ramp_time`, then held.
class RampHold final : public TimeFunction {
 public:
  RampHold(double v, double t_ramp) : v_(v), t_ramp_(t_ramp) {}
  double value(double t) const override { return v_ * std::clamp(t / t_ramp_, 0.0, 1.0); }
  double rate(double t) const override { return (t >= 0.0 && t < t_ramp_) ? v_ / t_ramp_ : 0.0; }

 private:
  double v_, t_ramp_;
};

// amplitude * sin(pi t / duration) for 0 <= t <= duration, zero after: a smooth pulse for waves.
class HalfSine final : public TimeFunction {
 public:
  HalfSine(double a, double d) : a_(a), d_(d) {}
  double value(double t) const override { return (t >= 0.0 && t <= d_) ? a_ * std::sin(std::numbers::pi * t / d_) : 0.0; }
  double rate(double t) const override {
    return (t >= 0.0 && t <= d_) ? a_ * std::numbers::pi / d_ * std::cos(std::numbers::pi * t / d_) : 0.0;
  }

 private:
  double a_, d_;
};

// Piecewise linear through (t_k, v_k); constant before the first and after the last point.
class Table final : public TimeFunction {
 public:
  Table(std::vector<double> t, std::vector<double> v) : t_(std::move(t)), v_(std::move(v)) {}
  double value(double t) const override {
    if (t <= t_.front()) return v_.front();
    if (t >= t_.back()) return v_.back();
    std::size_t k = segment(t);
    double s = (t - t_[k]) / (t_[k + 1] - t_[k]);
    return v_[k] + s * (v_[k + 1] - v_[k]);
  }
  double rate(double t) const override {
    if (t < t_.front() || t >= t_.back()) return 0.0;
    std::size_t k = segment(t);
    return (v_[k + 1] - v_[k]) / (t_[k + 1] - t_[k]);
  }

 private:
  std::size_t segment(double t) const {
    auto it = std::upper_bound(t_.begin(), t_.end(), t);
    return static_cast<std::size_t>(std::distance(t_.begin(), it)) - 1;
  }
  std::vector<double> t_, v_;
};

const bool registered_constant = register_time_function(
    "constant", [](NodeReader& r) -> TimeFunctionPtr { return std::make_shared<Constant>(r.required_number("value")); });

const bool registered_ramp = register_time_function(
    "ramp", [](NodeReader& r) -> TimeFunctionPtr { return std::make_shared<Ramp>(r.required_number("rate")); });

const bool registered_ramp_hold = register_time_function("ramp_hold", [](NodeReader& r) -> TimeFunctionPtr {
  double value = r.required_number("value");
  double t_ramp = r.required_number("ramp_time");
  r.require_positive("ramp_time", t_ramp);
  return std::make_shared<RampHold>(value, t_ramp > 0 ? t_ramp : 1.0);
});

const bool registered_half_sine = register_time_function("half_sine", [](NodeReader& r) -> TimeFunctionPtr {
  double amplitude = r.required_number("amplitude");
  double duration = r.required_number("duration");
  r.require_positive("duration", duration);
  return std::make_shared<HalfSine>(amplitude, duration > 0 ? duration : 1.0);
});

const bool registered_table = register_time_function("table", [](NodeReader& r) -> TimeFunctionPtr {
  r.mark_known("points");
  YAML::Node points = r.raw("points");
  std::vector<double> t, v;
  bool ok = points.IsSequence() && points.size() >= 1;
  for (std::size_t k = 0; ok && k < points.size(); ++k) {
    ok = points[k].IsSequence() && points[k].size() == 2;
    std::optional<double> tk, vk;
    if (ok) {
      tk = parse_number(points[k][0]);
      vk = parse_number(points[k][1]);
    }
    ok = ok && tk.has_value() && vk.has_value();
    if (!ok) break;
    const double tv = tk.value_or(0.0), vv = vk.value_or(0.0);
    if (!t.empty() && tv <= t.back()) {
      r.error("points", "times must increase strictly");
      return std::make_shared<Constant>(0.0);
    }
    t.push_back(tv);
    v.push_back(vv);
  }
  if (!ok) {
    r.error("points", "expected a list of [time, value] pairs");
    return std::make_shared<Constant>(0.0);
  }
  return std::make_shared<Table>(std::move(t), std::move(v));
});

}  // namespace

TimeFunctionPtr constant_function(double value) { return std::make_shared<Constant>(value); }

TimeFunctionPtr read_time_function(NodeReader& parent, const std::string& key) {
  parent.mark_known(key);
  YAML::Node node = parent.raw(key);
  if (node.IsScalar()) {
    auto value = parse_number(node);
    if (!value) parent.error(key, not_a_number(node) + ", or a map {function: NAME, ...}");
    return constant_function(value.value_or(0.0));
  }
  if (!node.IsMap()) {
    parent.error(key, "expected a number or a map {function: NAME, ...}");
    return constant_function(0.0);
  }
  NodeReader reader = parent.child(key);
  std::string name = reader.string("function", "");
  auto& registry = time_function_registry();
  auto entry = registry.find(name);
  if (entry == registry.end()) {
    std::string known;
    for (const auto& [n, f] : registry) known += (known.empty() ? "" : ", ") + n;
    reader.error("function", fmt::format("unknown time function '{}' (known: {})", name, known));
    return constant_function(0.0);
  }
  TimeFunctionPtr fn = entry->second(reader);
  reader.finish();
  return fn;
}

}  // namespace muppm
