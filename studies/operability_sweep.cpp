#include "operability_sweep.h"

#include "operability_case.h"
#include "parallel_cases.h"

#include <fmt/format.h>

#include <mutex>
#include <sstream>
#include <stdexcept>

namespace gsp::studies {

namespace {

// A quoted CSV field: doubled quotes inside.
std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s)
    q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::vector<std::string> split(const std::string& row, size_t fields) {
  std::vector<std::string> out;
  size_t from = 0;
  while (out.size() + 1 < fields) {
    const size_t comma = row.find(',', from);
    if (comma == std::string::npos) throw std::invalid_argument("too few fields");
    out.push_back(row.substr(from, comma - from));
    from = comma + 1;
  }
  out.push_back(row.substr(from));
  return out;
}

double to_double(const std::string& s) {
  size_t used = 0;
  const double v = std::stod(s, &used);
  if (used != s.size()) throw std::invalid_argument("not a number: " + s);
  return v;
}

constexpr size_t kFields = 34;

}  // namespace

std::string caseHeader() {
  return "case,hs_m,tp_s,heading_deg,seed,outcome,time_s,stage,leg,value,bound,max_position_error_m,"
         "max_angle_error_rad,rms_position_error_m,rms_angle_error_rad,max_leg_speed_m_s,max_leg_force_N,"
         "max_stroke_use,simulated_s,method,screened_use,windows,largest_stroke_use,largest_leg_speed_m_s,"
         "largest_leg_force_N,largest_position_error_m,largest_angle_error_rad,estimated_stroke_use,"
         "estimated_leg_speed_m_s,estimated_leg_force_N,estimated_position_error_m,estimated_angle_error_rad,limit,"
         "cause";
}

std::string caseRow(size_t index, const SweepCase& c) {
  const CaseOutcome& o = c.outcome;
  const OperabilityCase& s = c.sea;
  return fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}", index, s.hs, s.tp,
                     s.heading_deg, s.seed, o.workable() ? "workable" : "not workable", o.time, o.stage, o.leg, o.value,
                     o.bound, o.max_position_error, o.max_angle_error, o.rms_position_error, o.rms_angle_error,
                     o.max_leg_speed, o.max_leg_force, o.max_stroke_use, o.simulated, toString(o.method),
                     o.screened_use, o.windows, fmt::join(o.largest, ","), fmt::join(o.estimate, ","),
                     toString(o.limit), quoted(o.cause));
}

void readCaseRow(const std::string& row, size_t& index, SweepCase& c) {
  const std::vector<std::string> f = split(row, kFields);
  index = std::stoul(f[0]);
  const OperabilityCase& s = c.sea;
  if (to_double(f[1]) != s.hs || to_double(f[2]) != s.tp || to_double(f[3]) != s.heading_deg ||
      std::stoull(f[4]) != s.seed)
    throw std::invalid_argument("case " + f[0] + " is another sea than this sweep's");
  CaseOutcome& o = c.outcome;
  o.time = to_double(f[6]);
  o.stage = std::stoi(f[7]);
  o.leg = std::stoi(f[8]);
  o.value = to_double(f[9]);
  o.bound = to_double(f[10]);
  o.max_position_error = to_double(f[11]);
  o.max_angle_error = to_double(f[12]);
  o.rms_position_error = to_double(f[13]);
  o.rms_angle_error = to_double(f[14]);
  o.max_leg_speed = to_double(f[15]);
  o.max_leg_force = to_double(f[16]);
  o.max_stroke_use = to_double(f[17]);
  o.simulated = to_double(f[18]);
  if (f[19] != toString(CaseMethod::simulated) && f[19] != toString(CaseMethod::screened))
    throw std::invalid_argument("unknown method \"" + f[19] + "\"");
  o.method = f[19] == toString(CaseMethod::screened) ? CaseMethod::screened : CaseMethod::simulated;
  o.screened_use = to_double(f[20]);
  o.windows = std::stoi(f[21]);
  for (int q = 0; q < kEstimatedLimits; ++q) {
    o.largest[static_cast<std::size_t>(q)] = to_double(f[22 + static_cast<std::size_t>(q)]);
    o.estimate[static_cast<std::size_t>(q)] = to_double(f[27 + static_cast<std::size_t>(q)]);
  }
  o.limit = OperabilityLimit::fault;
  bool known = false;
  for (OperabilityLimit l :
       {OperabilityLimit::none, OperabilityLimit::reference, OperabilityLimit::stroke, OperabilityLimit::leg_speed,
        OperabilityLimit::leg_force, OperabilityLimit::condition, OperabilityLimit::plate2_position,
        OperabilityLimit::plate2_angle, OperabilityLimit::fault})
    if (f[32] == toString(l)) {
      o.limit = l;
      known = true;
    }
  if (!known) throw std::invalid_argument("unknown limit \"" + f[32] + "\"");
  const std::string& q = f[33];
  if (q.size() < 2 || q.front() != '"' || q.back() != '"') throw std::invalid_argument("the cause is not quoted");
  o.cause.clear();
  for (size_t k = 1; k + 1 < q.size(); ++k) {
    o.cause += q[k];
    if (q[k] == '"') ++k;  // a doubled quote
  }
  c.done = true;
}

void runSweep(const OperabilityOptions& o, std::vector<SweepCase>& cases, int jobs,
              const std::function<void(size_t)>& finished) {
  std::mutex lock;
  forEachInParallel(cases.size(), jobs, [&](size_t k) {
    if (cases[k].done) return;
    CaseOutcome outcome = runOperabilityCase(o, cases[k].sea);
    const std::lock_guard<std::mutex> guard(lock);
    cases[k].outcome = std::move(outcome);
    cases[k].done = true;
    finished(k);
  });
}

}  // namespace gsp::studies
