// Loads as functions of time. Each kind is a small class in time_function.cpp that registers
// itself under its name; the case reader and the loads never name a kind.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>

#include "muppm/io/node_reader.hpp"

namespace muppm {

class TimeFunction {
 public:
  virtual ~TimeFunction() = default;
  virtual double value(double t) const = 0;
  virtual double rate(double t) const = 0;  // d value / dt
};

using TimeFunctionPtr = std::shared_ptr<const TimeFunction>;
using TimeFunctionFactory = std::function<TimeFunctionPtr(NodeReader&)>;

std::map<std::string, TimeFunctionFactory>& time_function_registry();
bool register_time_function(const std::string& name, TimeFunctionFactory factory);

// Reads a time function: a plain number (constant) or a map {function: NAME, ...}.
TimeFunctionPtr read_time_function(NodeReader& parent, const std::string& key);

TimeFunctionPtr constant_function(double value);

}  // namespace muppm
