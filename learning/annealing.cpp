#include "learning/annealing.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "core/error.h"

namespace learning {

namespace {

void Require(bool ok, const std::string& field, const std::string& expected) {
  if (!ok) throw core::InputError("anneal config: field '" + field + "': expected " + expected);
}

bool Finite(const Eigen::Vector2d& v) { return std::isfinite(v[0]) && std::isfinite(v[1]); }

// geometric interpolation from a (move 1) to b (last move)
double Geometric(double a, double b, int iteration, int iterations) {
  if (iterations <= 1 || iteration <= 1) return a;
  if (iteration >= iterations) return b;
  const double t = static_cast<double>(iteration - 1) / (iterations - 1);
  return a * std::pow(b / a, t);
}

std::string Num(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, r.ptr);
}

// the whole field must be a number (from_chars accepts nan and inf, as the trace writer emits)
double ParseField(const std::string& text, const std::string& where, const std::string& column) {
  double v = 0;
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, v);
  if (text.empty() || r.ec != std::errc() || r.ptr != end)
    throw core::InputError(where + ": column " + column + ": '" + text + "' (expected a number)");
  return v;
}

}  // namespace

void ValidateAnnealConfig(const AnnealConfig& c) {
  Require(Finite(c.lower), "lower", "two finite numbers");
  Require(Finite(c.upper), "upper", "two finite numbers");
  Require(c.lower[0] < c.upper[0] && c.lower[1] < c.upper[1], "lower/upper",
          "lower < upper on both axes");
  Require(c.iterations >= 1, "iterations", "an integer >= 1");
  Require(std::isfinite(c.initial_temperature) && c.initial_temperature > 0.0,
          "initial_temperature", "a finite number > 0 (fitness units)");
  Require(std::isfinite(c.final_temperature) && c.final_temperature > 0.0, "final_temperature",
          "a finite number > 0 (fitness units)");
  Require(c.final_temperature <= c.initial_temperature, "final_temperature",
          "<= initial_temperature (cooling)");
  Require(std::isfinite(c.initial_step_fraction) && c.initial_step_fraction > 0.0 &&
              c.initial_step_fraction <= 1.0,
          "initial_step_fraction", "a number in (0, 1]");
  Require(std::isfinite(c.final_step_fraction) && c.final_step_fraction > 0.0 &&
              c.final_step_fraction <= c.initial_step_fraction,
          "final_step_fraction", "a number in (0, initial_step_fraction]");
  if (c.start) {
    const Eigen::Vector2d& s = *c.start;
    Require(Finite(s), "start", "two finite numbers");
    Require(s[0] >= c.lower[0] && s[0] <= c.upper[0] && s[1] >= c.lower[1] && s[1] <= c.upper[1],
            "start", "a point inside [lower, upper]");
  }
}

double AnnealTemperature(const AnnealConfig& c, int iteration) {
  return Geometric(c.initial_temperature, c.final_temperature, iteration, c.iterations);
}

double AnnealStepFraction(const AnnealConfig& c, int iteration) {
  return Geometric(c.initial_step_fraction, c.final_step_fraction, iteration, c.iterations);
}

double ReflectIntoRange(double x, double lo, double hi) {
  const double w = hi - lo;
  const double period = 2.0 * w;
  double d = std::fmod(x - lo, period);
  if (d < 0.0) d += period;
  if (d > w) d = period - d;
  const double r = lo + d;
  // guard the last rounding step
  return r < lo ? lo : (r > hi ? hi : r);
}

AnnealResult Anneal(const AnnealConfig& config,
                    const std::function<double(const Eigen::Vector2d&, int)>& fitness, core::Rng& rng,
                    const std::function<void(const AnnealTraceRow&)>& on_iteration) {
  ValidateAnnealConfig(config);
  if (!fitness) throw std::invalid_argument("Anneal: fitness function is empty");
  const Eigen::Vector2d box = config.upper - config.lower;
  AnnealResult result;
  result.trace.reserve(config.iterations + 1);

  AnnealTraceRow row;
  row.iteration = 0;
  row.temperature = config.initial_temperature;
  row.candidate = config.start ? *config.start : Eigen::Vector2d(0.5 * (config.lower + config.upper));
  row.candidate_fitness = fitness(row.candidate, 0);
  if (!std::isfinite(row.candidate_fitness)) {
    throw std::runtime_error("Anneal: fitness at the start point is not finite");
  }
  row.accepted = true;
  row.current = row.best = row.candidate;
  row.current_fitness = row.best_fitness = row.candidate_fitness;
  result.trace.push_back(row);
  if (on_iteration) on_iteration(row);

  for (int k = 1; k <= config.iterations; ++k) {
    const double temperature = AnnealTemperature(config, k);
    const double step = AnnealStepFraction(config, k);
    Eigen::Vector2d candidate;
    for (int i = 0; i < 2; ++i) {
      const double x = row.current[i] + rng.Normal(0.0, step * box[i]);
      candidate[i] = ReflectIntoRange(x, config.lower[i], config.upper[i]);
    }
    const double f = fitness(candidate, k);
    bool accept = false;
    if (std::isfinite(f)) {
      if (f >= row.current_fitness) {
        accept = true;
      } else {
        accept = rng.Uniform01() < std::exp((f - row.current_fitness) / temperature);
      }
    }
    row.iteration = k;
    row.temperature = temperature;
    row.candidate = candidate;
    row.candidate_fitness = f;
    row.accepted = accept;
    if (accept) {
      row.current = candidate;
      row.current_fitness = f;
      // strict: the earliest of equal bests is kept
      if (f > row.best_fitness) {
        row.best = candidate;
        row.best_fitness = f;
      }
    }
    result.trace.push_back(row);
    if (on_iteration) on_iteration(row);
  }
  result.best = row.best;
  result.best_fitness = row.best_fitness;
  result.evaluations = static_cast<int>(result.trace.size());
  return result;
}

std::string AnnealTraceCsvHeader() {
  return "iteration,temperature,radius,offset,fitness,accepted,current_radius,current_offset,"
         "current_fitness,best_radius,best_offset,best_fitness";
}

std::string AnnealTraceCsvRow(const AnnealTraceRow& r) {
  std::string s = std::to_string(r.iteration);
  for (double v : {r.temperature, r.candidate[0], r.candidate[1], r.candidate_fitness}) {
    s += ',' + Num(v);
  }
  s += r.accepted ? ",1" : ",0";
  for (double v : {r.current[0], r.current[1], r.current_fitness, r.best[0], r.best[1],
                   r.best_fitness}) {
    s += ',' + Num(v);
  }
  return s;
}

std::string AnnealTraceCsv(const std::vector<AnnealTraceRow>& trace) {
  std::string s = AnnealTraceCsvHeader() + "\n";
  for (const auto& r : trace) s += AnnealTraceCsvRow(r) + "\n";
  return s;
}

std::vector<AnnealTraceRow> ReadAnnealTraceCsv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::InputError(path + ": cannot open the phase-1 trace (expected a readable CSV file)");
  std::stringstream buf;
  buf << in.rdbuf();
  const std::string text = buf.str();
  std::vector<std::string> lines;
  std::stringstream ss(text);
  for (std::string line; std::getline(ss, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  const std::string header = AnnealTraceCsvHeader();
  if (lines.empty() || lines[0] != header)
    throw core::InputError(path + ":1: unknown header '" + (lines.empty() ? "" : lines[0]) + "' (expected '" +
                     header + "')");
  std::vector<std::string> columns;
  {
    std::stringstream hs(header);
    for (std::string c; std::getline(hs, c, ',');) columns.push_back(c);
  }
  std::vector<AnnealTraceRow> rows;
  for (size_t i = 1; i < lines.size(); ++i) {
    const std::string where = path + ":" + std::to_string(i + 1);
    std::vector<std::string> f;
    std::stringstream ls(lines[i]);
    for (std::string c; std::getline(ls, c, ',');) f.push_back(c);
    if (!lines[i].empty() && lines[i].back() == ',') f.push_back("");
    if (f.size() != columns.size())
      throw core::InputError(where + ": " + std::to_string(f.size()) + " fields (expected " +
                       std::to_string(columns.size()) + ": " + header + ")");
    std::vector<double> v(f.size());
    for (size_t k = 0; k < f.size(); ++k) v[k] = ParseField(f[k], where, columns[k]);
    if (!(v[0] >= 0 && v[0] == std::floor(v[0]) && v[0] <= std::numeric_limits<int>::max()))
      throw core::InputError(where + ": column iteration: '" + f[0] + "' (expected a whole number >= 0)");
    if (f[5] != "0" && f[5] != "1")
      throw core::InputError(where + ": column accepted: '" + f[5] + "' (expected 0 or 1)");
    for (size_t k : {2, 3, 9, 10})
      if (!std::isfinite(v[k])) throw core::InputError(where + ": column " + columns[k] + ": expected a finite number");
    AnnealTraceRow r;
    r.iteration = static_cast<int>(v[0]);
    r.temperature = v[1];
    r.candidate = {v[2], v[3]};
    r.candidate_fitness = v[4];
    r.accepted = f[5] == "1";
    r.current = {v[6], v[7]};
    r.current_fitness = v[8];
    r.best = {v[9], v[10]};
    r.best_fitness = v[11];
    rows.push_back(r);
  }
  if (rows.empty()) throw core::InputError(path + ": no rows after the header (expected one per evaluation)");
  return rows;
}

}  // namespace learning
