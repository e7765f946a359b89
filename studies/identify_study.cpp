#include "identify_study.h"

#include "option_rows.h"
#include "study_rows.h"

#include "gsp/content_hash.h"
#include "gsp/input_file.h"
#include "gsp/robot_file.h"
#include "gsp/robot_file_writer.h"
#include "gsp/stage_model.h"

#include <fmt/format.h>

namespace gsp::studies {

namespace {

using O = IdentifyOptions;

// Six column names, or none (gsp simulate's).
OptionRow<O> columns_row(std::string flag, std::vector<std::string> O::*field, std::string help) {
  OptionRow<O> row;
  row.flag = std::move(flag);
  row.type = ValueType::texts;
  row.min_tokens = 6;
  row.max_tokens = 6;
  row.help = std::move(help);
  row.default_words = "gsp simulate's for the stage";
  row.parse = [field](const std::vector<std::string>& t, O& o, const ParseContext&) {
    expectTokens(t, 6, 6, "six column names, one per leg");
    for (const std::string& name : t)
      if (name.empty() || name.find('\0') != std::string::npos)
        throw OptionValueError("a column name must be a non-empty text");
    o.*field = t;
  };
  row.format = [field](const O& o) { return o.*field; };
  row.copy = copyOf(field);
  return row;
}

OptionTable<O> make_table() {
  OptionTable<O> table{
      inputFileRow<O>("", "--record", &O::record,
                      "the recorded run: a CSV with a header (gsp simulate's time_series.csv, or a rig's log with "
                      "--length-columns and --force-columns)"),
      recordedStageRow<O>(&O::stage, "the stage recorded, on a still base: lower (stage 1) or upper (stage 2)"),
      stageRobotRow<O>(&O::robot,
                       "the nominal robot: its geometry, its first guess of the parameters and the prediction "
                       "compared against"),
      numberRow<O>("", "--corner", &O::corner, openLow(0, 1000), "Hz",
                   "the zero-phase low-pass on the plate's motion and the parallel filter on the equations (below a "
                   "quarter of the record's rate; the excitation's band well below it)"),
      numberRow<O>("", "--validation", &O::validation, closed(0, 0.8), "",
                   "the record's last part kept out of the fit and predicted, as a fraction"),
      numberRow<O>("", "--max-condition", &O::max_condition, closed(10, 1e12), "",
                   "refuse a record whose column-scaled regressor's condition number is above this"),
      flagRow<O>("", "--coulomb", &O::coulomb, "identify each leg's Coulomb friction (--coulomb=false: leave it out)"),
      textRow<O>("", "--time-column", &O::time_column, "the time's column (s)"),
      columns_row("--length-columns", &O::length_columns, "the six legs' length columns (m)"),
      columns_row("--force-columns", &O::force_columns,
                  "the six drives' force columns (N, or motor currents with --force-constant)"),
      numberRow<O>("", "--force-constant", &O::force_constant, openLow(0, 1e9), "N per unit",
                   "N per the force columns' unit: 1 for forces in N, a drive's force constant (N/A, the motor's "
                   "torque constant times 2 pi over the screw lead) for motor currents"),
      strictInertiaRow<O>("", &O::strict_inertia),
      outDirectoryRow<O>(&O::out),
  };
  return table;
}

}  // namespace

const OptionTable<IdentifyOptions>& identifyOptionTable() {
  static const OptionTable<IdentifyOptions> table = make_table();
  return table;
}

std::optional<OptionProblem> findIdentifyProblem(const IdentifyOptions& o) {
  if (auto p = findRowProblem(identifyOptionTable(), o)) return OptionProblem{{p->first}, p->second};
  return std::nullopt;
}

IdentificationOptions identificationOptions(const IdentifyOptions& o) {
  IdentificationOptions io;
  io.corner = o.corner;
  io.validation_fraction = o.validation;
  io.max_condition = o.max_condition;
  io.coulomb = o.coulomb;
  return io;
}

void identifyRecord(const RobotDescription& nominal, const StageRecord& record, const IdentificationOptions& io,
                    const std::string& source, IdentifyResult& out) {
  const StageModel model = makeStageModel(nominal);
  out.nominal = nominal;
  out.record_seconds = record.time.back() - record.time.front();
  out.record_rate = static_cast<double>(record.time.size() - 1) / out.record_seconds;
  out.fit = identifyStage(model, record, io);

  const int nb = out.fit.base_count();
  const Eigen::VectorXd beta = out.fit.estimate.head(nb);
  out.written = consistentParameters(standardParameters(model), writtenOffsets(out.nominal), out.fit.basis, beta,
                                     &out.fit.covariance);
  const int dry = out.fit.dry_friction_terms;
  Vector6d coulomb = Vector6d::Zero(), rise = Vector6d::Zero();
  for (int i = 0; i < 6; ++i) {
    const LegActuator& a = out.nominal.actuators[static_cast<size_t>(i)];
    coulomb[i] = dry >= 1 ? out.fit.estimate[nb + i] : (out.nominal.has_actuators ? a.coulomb : 0.0);
    rise[i] = dry == 2 ? out.fit.estimate[nb + 6 + i] : a.breakaway - a.coulomb;
  }
  out.identified = robotWithParameters(out.nominal, out.written.theta, coulomb, &rise);
  out.identified.name = out.nominal.name + " identified";
  out.written_base = out.fit.estimate;
  out.written_base.head(nb) = out.fit.basis.combine(out.written.theta);
  for (int i = 0; i < 6; ++i) {
    const LegActuator& a = out.identified.actuators[static_cast<size_t>(i)];
    if (dry >= 1) out.written_base[nb + i] = a.coulomb;
    if (dry == 2) out.written_base[nb + 6 + i] = a.breakaway - a.coulomb;
  }
  out.robot_file_text = robotFileText(
      out.identified, fmt::format("{}: identified by gsp identify from {},\n"
                                  "{:.1f} s at {:.6g} Hz; the nominal robot {}.\n"
                                  "Bodies and drives per leg; the top cross as the nominal one (made physical), the\n"
                                  "piston holding what the record says of both; the payload in the plate. Bodies and\n"
                                  "terms the record cannot identify keep the nominal robot's values (or the nearest\n"
                                  "physical ones). The screw lead, the Stribeck speed, the force loop and the\n"
                                  "torque-speed curve are the nominal robot's: identification does not see them.",
                                  out.identified.name, source, out.record_seconds, out.record_rate,
                                  out.nominal.source.empty() ? out.nominal.name : out.nominal.source));
}

IdentifyResult runIdentify(const IdentifyOptions& o) {
  if (o.record.empty()) throw OptionError("--record", "is required: the recorded run to identify from");
  IdentifyResult out;
  RobotFileOptions robot_options;
  robot_options.strict_inertia = o.strict_inertia;
  out.nominal = loadRobot(stageRobotName(o.stage, o.robot), robot_options);
  const StageModel nominal = makeStageModel(out.nominal);

  std::string problem;
  const std::optional<std::string> text = readInputFile(o.record, kMaxMotionFileBytes, problem);
  if (!text) throw RecordFileError(o.record + ": " + problem);
  out.record_sha256 = sha256Text(*text);
  const int stage = static_cast<int>(o.stage);
  out.columns = simulateColumns(stage, recordHeader(*text, o.record));
  out.columns.time = o.time_column;
  for (size_t i = 0; i < 6; ++i) {
    if (!o.length_columns.empty()) out.columns.lengths[i] = o.length_columns[i];
    if (!o.force_columns.empty()) out.columns.forces[i] = o.force_columns[i];
  }
  out.columns.force_constant = o.force_constant;
  const StageRecord record = parseStageRecord(*text, o.record, out.columns, nominal);

  identifyRecord(out.nominal, record, identificationOptions(o), fmt::format("{} ({})", o.record, out.record_sha256),
                 out);
  // The text must read back as the robot it says (a file gsp simulate can use).
  parseRobotText(out.robot_file_text, "the identified robot", robot_options);
  return out;
}

}  // namespace gsp::studies
