#include "experiments/validation_experiment.h"

#include <cmath>
#include <map>
#include <memory>
#include <utility>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "io/report_writer.h"
#include "experiments/scenarios.h"
#include "primitives/backends.h"
#include "primitives/motion_validation.h"
#include "simd/peak.h"
#include "simd/width.h"

namespace vamrmp {
namespace {

// The process-wide certified-windows switch (primitives/motion_validation.h)
// for one method's runs, put back as it was when they end (an error return
// included).
class ScopedCertifiedWindows {
 public:
  explicit ScopedCertifiedWindows(bool on) : before_(CertifiedWindows()) {
    SetCertifiedWindows(on);
  }
  ~ScopedCertifiedWindows() { SetCertifiedWindows(before_); }
  ScopedCertifiedWindows(const ScopedCertifiedWindows&) = delete;
  ScopedCertifiedWindows& operator=(const ScopedCertifiedWindows&) = delete;

 private:
  const bool before_;
};

// A 64-bit mix (SplitMix64's finaliser) so that every (setting, motion) gets
// an independent, reproducible seed.
uint64_t Mix(uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

double NominalPairChecks(const Team& team, std::size_t timesteps) {
  const double obstacles = static_cast<double>(team.world().size());
  double per_t = 0;
  for (std::size_t i = 0; i < team.size(); ++i) {
    const RobotLayout& L = team.model(i).layout();
    per_t += L.num_spheres * obstacles;
    for (std::size_t p = 0; p < L.num_self_pairs; ++p) {
      const uint32_t a = L.self_pairs[2 * p], b = L.self_pairs[2 * p + 1];
      per_t += double(L.group_begin[a + 1] - L.group_begin[a]) *
               double(L.group_begin[b + 1] - L.group_begin[b]);
    }
    for (std::size_t j = i + 1; j < team.size(); ++j) {
      per_t += double(L.num_spheres) * double(team.model(j).num_spheres());
    }
  }
  return per_t * static_cast<double>(timesteps);
}

}  // namespace

std::string ValidationMethod::Name() const {
  if (backend != "vamrmp") return backend;
  return absl::StrFormat("%s-%s%s", MvOrderName(order), PackingName(packing),
                         windows ? "-windows" : "");
}

std::vector<ValidationMethod> AllValidationMethods() {
  std::vector<ValidationMethod> m;
  for (const MvOrder o : {MvOrder::kCombined, MvOrder::kHierarchical}) {
    for (const Packing p : {Packing::kRake, Packing::kLinear}) m.push_back({"vamrmp", o, p});
  }
  m.push_back({"vamrmp", MvOrder::kCombined, Packing::kRake, /*windows=*/true});
  m.push_back({"ss"});
  m.push_back({"fcl"});
  return m;
}

absl::StatusOr<ValidationMethod> ParseValidationMethod(const std::string& name) {
  for (const ValidationMethod& m : AllValidationMethods()) {
    if (m.Name() == name) return m;
  }
  return absl::InvalidArgumentError(absl::StrFormat(
      "unknown method '%s' (known: combined-rake, combined-linear, hierarchical-rake, "
      "hierarchical-linear, combined-rake-windows, ss, fcl)",
      name));
}

absl::StatusOr<ValidationExperimentResult> RunValidationExperiment(
    const ValidationExperimentOptions& o, std::ostream* progress,
    const ValidationExperimentHooks& hooks) {
  if (o.motions <= 0) {
    return absl::InvalidArgumentError(
        absl::StrFormat("motions must be positive, got %d", o.motions));
  }
  if (o.methods.empty()) return absl::InvalidArgumentError("no methods to run");
  if (o.fcl_exhaustive_every <= 0) {
    return absl::InvalidArgumentError(
        absl::StrFormat("fcl_exhaustive_every must be positive, got %d", o.fcl_exhaustive_every));
  }
  const Clock::time_point wall = Clock::now();
  ValidationExperimentResult result;
  result.options = o;
  result.simd_target = ActiveSimdTargetName();
  result.peak_flops = MeasurePeakFlops(0.1);
  result.peak_pair_checks_per_second = result.peak_flops / kFlopsPerSpherePairTest;
  for (const int size : o.sizes) {
    for (const bool obstacles : o.obstacles) {
      absl::StatusOr<Scenario> s = MakeScenario({"cage", size, obstacles, o.panda_spheres});
      if (!s.ok()) return s.status();
      result.settings.push_back(s->label);
      // One backend per name, shared by the variants that use it.
      std::map<std::string, std::unique_ptr<ValidationBackend>> backends;
      for (const std::string name : {"ss", "fcl", "vamrmp"}) {
        bool used = name == std::string("ss");
        for (const ValidationMethod& m : o.methods) used |= m.backend == name;
        if (!used) continue;
        absl::StatusOr<std::unique_ptr<ValidationBackend>> b = MakeValidationBackend(name, s->team);
        if (!b.ok()) return b.status();
        backends[name] = *std::move(b);
      }
      int valid = 0;
      const Clock::time_point setting_start = Clock::now();
      for (int k = 0; k < o.motions; ++k) {
        if (hooks.done != nullptr) {
          auto it = hooks.done->find({s->label, k});
          if (it != hooks.done->end()) {
            valid += it->second.sphere_valid;
            result.motions.push_back(it->second);
            continue;
          }
        }
        const uint64_t seed =
            Mix(o.seed ^ Mix(uint64_t(size) << 32 | uint64_t(obstacles) << 16 | k));
        absl::StatusOr<std::vector<std::vector<float>>> a =
            SampleValidComposite(*s, Mix(seed), /*goal_region=*/true);
        if (!a.ok()) return a.status();
        absl::StatusOr<std::vector<std::vector<float>>> b =
            SampleValidComposite(*s, Mix(seed + 1), /*goal_region=*/true);
        if (!b.ok()) return b.status();
        absl::StatusOr<PathSet> paths = DiscretiseCompositeMotion(*a, *b);
        if (!paths.ok()) return paths.status();

        MotionRecord rec;
        rec.setting = s->label;
        rec.motion = k;
        rec.timesteps = MaxTimesteps(*paths);
        rec.nominal_pair_checks = NominalPairChecks(*s->team, rec.timesteps);
        const absl::StatusOr<bool> sphere_valid = backends.at("ss")->MotionValidation(*paths);
        if (!sphere_valid.ok()) return sphere_valid.status();
        rec.sphere_valid = *sphere_valid;
        valid += rec.sphere_valid;
        if (backends.count("fcl")) {
          const absl::StatusOr<bool> fcl_valid = backends.at("fcl")->MotionValidation(*paths);
          if (!fcl_valid.ok()) return fcl_valid.status();
          rec.fcl_ran = true;
          rec.fcl_valid = *fcl_valid;
        }
        for (const bool early : {true, false}) {
          if (early ? !o.early_termination : !o.exhaustive) continue;
          std::vector<MethodRun>& runs = early ? rec.early : rec.exhaustive;
          for (const ValidationMethod& m : o.methods) {
            MethodRun run;
            const bool skip = !early && m.backend == "fcl" && k % o.fcl_exhaustive_every != 0;
            if (!skip) {
              ValidationBackend& backend = *backends.at(m.backend);
              const MvOptions mv{m.order, m.packing, /*check_environment=*/true, early};
              const ScopedCertifiedWindows windows(m.windows);
              const absl::StatusOr<bool> valid_run =
                  backend.MotionValidation(*paths, mv, &run.effort);
              if (!valid_run.ok()) return valid_run.status();
              run.valid = *valid_run;
              // Same spheres, same answer: anything else is a bug, not noise.
              if (m.backend != "fcl" && run.valid != rec.sphere_valid) {
                return absl::InternalError(absl::StrFormat(
                    "%s motion %d: %s (%s) says %s but ss says %s", s->label, k, m.Name(),
                    early ? "early" : "exhaustive", run.valid ? "valid" : "invalid",
                    rec.sphere_valid ? "valid" : "invalid"));
              }
              if (m.backend == "fcl" && run.valid != rec.fcl_valid) {
                return absl::InternalError(absl::StrFormat(
                    "%s motion %d: fcl's exhaustive and early labels differ", s->label, k));
              }
              run.seconds =
                  MedianSeconds([&] { (void)backend.MotionValidation(*paths, mv); }, o.timing);
            }
            runs.push_back(run);
          }
        }
        if (hooks.on_motion) {
          if (absl::Status st = hooks.on_motion(rec); !st.ok()) return st;
        }
        result.motions.push_back(std::move(rec));
        if (progress != nullptr && ((k + 1) % 10 == 0 || k + 1 == o.motions)) {
          *progress << absl::StrFormat("[cage_validation] %s: %d/%d motions, %d valid, %.1f s\n",
                                       s->label, k + 1, o.motions, valid,
                                       SecondsSince(setting_start));
          progress->flush();
        }
      }
    }
  }
  result.wall_seconds = SecondsSince(wall);
  return result;
}

std::vector<ValidationSummaryRow> ValidationSummaryRows(const ValidationExperimentResult& r) {
  const auto& methods = r.options.methods;
  int fcl_index = -1, ss_index = -1;
  for (std::size_t k = 0; k < methods.size(); ++k) {
    if (methods[k].backend == "fcl") fcl_index = static_cast<int>(k);
    if (methods[k].backend == "ss") ss_index = static_cast<int>(k);
  }
  std::vector<ValidationSummaryRow> rows;
  for (const std::string& setting : r.settings) {
    std::vector<const MotionRecord*> recs;
    for (const MotionRecord& m : r.motions) {
      if (m.setting == setting) recs.push_back(&m);
    }
    int valid = 0, disagree = 0, fcl_labels = 0;
    for (const MotionRecord* m : recs) {
      valid += m->sphere_valid;
      if (m->fcl_ran) {
        ++fcl_labels;
        disagree += m->fcl_valid != m->sphere_valid;
      }
    }
    for (const bool early : {true, false}) {
      if (early ? !r.options.early_termination : !r.options.exhaustive) continue;
      for (std::size_t k = 0; k < methods.size(); ++k) {
        // Sums over the motions where this method, FCL and SS all ran (FCL's
        // exhaustive runs may be subsampled).
        double time = 0, fcl = 0, ss = 0, nominal = 0;
        uint64_t executed = 0, available = 0;
        int used = 0;
        for (const MotionRecord* m : recs) {
          const auto& runs = early ? m->early : m->exhaustive;
          if (runs[k].seconds < 0) continue;
          if (fcl_index >= 0 && runs[fcl_index].seconds < 0) continue;
          ++used;
          time += runs[k].seconds;
          if (fcl_index >= 0) fcl += runs[fcl_index].seconds;
          if (ss_index >= 0) ss += runs[ss_index].seconds;
          executed += runs[k].effort.executed;
          available += runs[k].effort.available;
          nominal += m->nominal_pair_checks;
        }
        ValidationSummaryRow row;
        row.setting = setting;
        row.early = early;
        row.method = methods[k].Name();
        row.valid = valid;
        row.motions = static_cast<int>(recs.size());
        row.fcl_labels = fcl_labels;
        row.fcl_disagrees = disagree;
        row.motions_used = used;
        row.seconds = time;
        row.vs_fcl = fcl > 0 && time > 0 ? fcl / time : NAN;
        row.vs_ss = ss > 0 && time > 0 ? ss / time : NAN;
        row.effort = available ? double(executed) / double(available) : NAN;
        row.pair_checks_per_second = !early && time > 0 ? nominal / time : NAN;
        rows.push_back(row);
      }
    }
  }
  return rows;
}

MarkdownTable ValidationSummaryTable(const ValidationExperimentResult& r) {
  MarkdownTable t({"setting", "mode", "method", "valid/total", "FCL disagrees", "time (ms)",
                   "vs FCL", "vs SS", "effort", "pair checks/s"});
  auto ratio = [](double x) {
    if (!(x > 0)) return std::string("-");
    return x >= 100 ? absl::StrFormat("%.0fx", x) : absl::StrFormat("%.1fx", x);
  };
  for (const ValidationSummaryRow& row : ValidationSummaryRows(r)) {
    std::string name = row.method;
    if (row.motions_used < row.motions) {
      name += absl::StrFormat(" (%d of %d motions)", row.motions_used, row.motions);
    }
    t.AddRow({row.setting, row.early ? "early" : "exhaustive", name,
              absl::StrFormat("%d/%d", row.valid, row.motions),
              row.fcl_labels ? absl::StrFormat("%d/%d", row.fcl_disagrees, row.fcl_labels)
                             : std::string("-"),
              absl::StrFormat("%.3f", 1e3 * row.seconds), ratio(row.vs_fcl), ratio(row.vs_ss),
              std::isnan(row.effort) ? std::string("-") : absl::StrFormat("%.3f", row.effort),
              std::isnan(row.pair_checks_per_second)
                  ? std::string("-")
                  : absl::StrFormat("%.3g", row.pair_checks_per_second)});
  }
  return t;
}

absl::Status WriteValidationCsv(const ValidationExperimentResult& r, const std::string& path) {
  std::string out =
      "setting,motion,timesteps,sphere_valid,fcl_valid,method,mode,seconds,valid,executed,"
      "available,nominal_pair_checks\n";
  for (const MotionRecord& m : r.motions) {
    for (const bool early : {true, false}) {
      const auto& runs = early ? m.early : m.exhaustive;
      for (std::size_t k = 0; k < runs.size(); ++k) {
        if (runs[k].seconds < 0) continue;
        out +=
            CsvRow({m.setting, absl::StrCat(m.motion), absl::StrCat(m.timesteps),
                    absl::StrCat(int(m.sphere_valid)),
                    m.fcl_ran ? absl::StrCat(int(m.fcl_valid)) : std::string(""),
                    r.options.methods[k].Name(), early ? "early" : "exhaustive",
                    absl::StrFormat("%.9g", runs[k].seconds), absl::StrCat(int(runs[k].valid)),
                    absl::StrCat(runs[k].effort.executed), absl::StrCat(runs[k].effort.available),
                    absl::StrFormat("%.0f", m.nominal_pair_checks)});
        out += '\n';
      }
    }
  }
  return WriteWholeFile(path, out);
}

absl::Status WriteValidationJson(const ValidationExperimentResult& r, const std::string& path) {
  std::string out = "{\n  \"experiment\": \"cage_validation\",\n";
  absl::StrAppend(&out, "  \"simd_target\": ", JsonString(r.simd_target), ",\n");
  absl::StrAppend(
      &out, "  \"seed\": ", r.options.seed, ",\n  \"motions_per_setting\": ", r.options.motions,
      ",\n  \"fcl_exhaustive_every\": ", r.options.fcl_exhaustive_every,
      ",\n  \"wall_seconds\": ", JsonNumber(r.wall_seconds),
      ",\n  \"peak_flops\": ", JsonNumber(r.peak_flops),
      ",\n  \"peak_pair_checks_per_second\": ", JsonNumber(r.peak_pair_checks_per_second), ",\n");
  // The table's rows, for experiments/plots.py.
  out += "  \"summary\": [\n";
  const std::vector<ValidationSummaryRow> rows = ValidationSummaryRows(r);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const ValidationSummaryRow& row = rows[k];
    absl::StrAppend(
        &out, "    {\"setting\": ", JsonString(row.setting), ", \"mode\": \"",
        row.early ? "early" : "exhaustive", "\", \"method\": ", JsonString(row.method),
        ", \"valid\": ", row.valid, ", \"motions\": ", row.motions,
        ", \"motions_used\": ", row.motions_used, ", \"fcl_disagrees\": ", row.fcl_disagrees,
        ", \"fcl_labels\": ", row.fcl_labels, ", \"seconds\": ", JsonNumber(row.seconds),
        ", \"vs_fcl\": ", JsonNumber(row.vs_fcl), ", \"vs_ss\": ", JsonNumber(row.vs_ss),
        ", \"effort\": ", JsonNumber(row.effort), "}", k + 1 < rows.size() ? ",\n" : "\n");
  }
  out += "  ],\n  \"runs\": [\n";
  bool first = true;
  for (const MotionRecord& m : r.motions) {
    for (const bool early : {true, false}) {
      const auto& runs = early ? m.early : m.exhaustive;
      for (std::size_t k = 0; k < runs.size(); ++k) {
        if (runs[k].seconds < 0) continue;
        absl::StrAppend(
            &out, first ? "" : ",\n", "    {\"setting\": ", JsonString(m.setting),
            ", \"motion\": ", m.motion, ", \"timesteps\": ", m.timesteps,
            ", \"sphere_valid\": ", m.sphere_valid ? "true" : "false",
            ", \"fcl_valid\": ", m.fcl_ran ? (m.fcl_valid ? "true" : "false") : "null",
            ", \"method\": ", JsonString(r.options.methods[k].Name()), ", \"mode\": \"",
            early ? "early" : "exhaustive", "\", \"seconds\": ", JsonNumber(runs[k].seconds),
            ", \"valid\": ", runs[k].valid ? "true" : "false",
            ", \"executed\": ", runs[k].effort.executed,
            ", \"available\": ", runs[k].effort.available,
            ", \"nominal_pair_checks\": ", absl::StrFormat("%.0f", m.nominal_pair_checks), "}");
        first = false;
      }
    }
  }
  out += "\n  ]\n}\n";
  return WriteWholeFile(path, out);
}

namespace {

// Keys of one method's run in a motion line: "early.combined-rake.seconds".
std::string RunKey(bool early, const ValidationMethod& m, const char* field) {
  return absl::StrCat(early ? "early." : "exhaustive.", m.Name(), ".", field);
}

}  // namespace

std::string ValidationRunDescription(const ValidationExperimentOptions& o) {
  std::vector<std::string> methods;
  for (const ValidationMethod& m : o.methods) methods.push_back(m.Name());
  return absl::StrFormat(
      "cage_validation v1; sizes=%s; obstacles=%s; motions=%d; seed=%d; methods=%s; early=%d; "
      "exhaustive=%d; fcl_exhaustive_every=%d; samples=%d; simd_target=%s",
      absl::StrJoin(o.sizes, ","),
      absl::StrJoin(o.obstacles, ",",
                    [](std::string* out, bool b) { out->append(b ? "on" : "off"); }),
      o.motions, o.seed, absl::StrJoin(methods, ","), o.early_termination, o.exhaustive,
      o.fcl_exhaustive_every, o.timing.samples, ActiveSimdTargetName()) +
         (o.panda_spheres == PandaSpheres::kVamp59
              ? ""
              : absl::StrCat("; panda_spheres=", PandaSpheresName(o.panda_spheres)));
}

std::string MotionLogHeader(const ValidationExperimentOptions& o) {
  return absl::StrCat("{\"record\": \"header\", \"experiment\": \"cage_validation\", \"run\": ",
                      JsonString(ValidationRunDescription(o)), "}");
}

std::string MotionRecordJson(const ValidationExperimentOptions& o, const MotionRecord& m) {
  std::string out = absl::StrCat(
      "{\"record\": \"motion\", \"setting\": ", JsonString(m.setting), ", \"motion\": ", m.motion,
      ", \"timesteps\": ", m.timesteps, ", \"sphere_valid\": ", m.sphere_valid ? "true" : "false",
      ", \"fcl_ran\": ", m.fcl_ran ? "true" : "false",
      ", \"fcl_valid\": ", m.fcl_valid ? "true" : "false",
      ", \"nominal_pair_checks\": ", absl::StrFormat("%.17g", m.nominal_pair_checks));
  for (const bool early : {true, false}) {
    const std::vector<MethodRun>& runs = early ? m.early : m.exhaustive;
    for (std::size_t k = 0; k < runs.size() && k < o.methods.size(); ++k) {
      absl::StrAppend(
          &out, ", ", JsonString(RunKey(early, o.methods[k], "seconds")), ": ",
          absl::StrFormat("%.17g", runs[k].seconds), ", ",
          JsonString(RunKey(early, o.methods[k], "valid")), ": ", runs[k].valid ? "true" : "false",
          ", ", JsonString(RunKey(early, o.methods[k], "executed")), ": ", runs[k].effort.executed,
          ", ", JsonString(RunKey(early, o.methods[k], "available")), ": ",
          runs[k].effort.available);
    }
  }
  return out + "}";
}

absl::StatusOr<std::map<std::pair<std::string, int>, MotionRecord>> ReadMotionLog(
    const std::string& path, const ValidationExperimentOptions& o) {
  absl::StatusOr<std::string> text = ReadWholeFile(path);
  if (!text.ok()) return text.status();
  std::map<std::pair<std::string, int>, MotionRecord> done;
  const std::vector<absl::string_view> lines = absl::StrSplit(*text, '\n');
  bool have_header = false;
  for (std::size_t n = 0; n < lines.size(); ++n) {
    if (lines[n].empty()) continue;
    const bool last = n + 1 == lines.size();  // no newline after it: cut off
    const std::string where = absl::StrFormat("%s line %d", path, n + 1);
    absl::StatusOr<FlatJsonObject> obj = ParseFlatJsonObject(lines[n]);
    if (!obj.ok() && last && have_header) break;
    if (!obj.ok())
      return absl::InvalidArgumentError(absl::StrCat(where, ": ", obj.status().message()));
    auto text_of = [&](const std::string& key, FlatJsonValue::Type type,
                       std::string* out) -> absl::Status {
      auto it = obj->find(key);
      if (it == obj->end() || it->second.type != type) {
        return absl::InvalidArgumentError(
            absl::StrFormat("%s: field '%s' is missing or of the wrong type", where, key));
      }
      *out = it->second.text;
      return absl::OkStatus();
    };
    std::string record;
    if (absl::Status st = text_of("record", FlatJsonValue::Type::kString, &record); !st.ok()) {
      return st;
    }
    if (!have_header) {
      std::string run;
      if (record != "header") {
        return absl::InvalidArgumentError(absl::StrFormat("%s: no header line", where));
      }
      if (absl::Status st = text_of("run", FlatJsonValue::Type::kString, &run); !st.ok()) return st;
      if (run != ValidationRunDescription(o)) {
        return absl::FailedPreconditionError(absl::StrFormat(
            "cannot resume '%s': it was written by the run (%s), this is the run (%s)", path, run,
            ValidationRunDescription(o)));
      }
      have_header = true;
      continue;
    }
    if (record != "motion") {
      return absl::InvalidArgumentError(absl::StrFormat("%s: unknown record '%s'", where, record));
    }
    MotionRecord m;
    std::string v;
    auto number = [&](const std::string& key, double* out) -> absl::Status {
      if (absl::Status st = text_of(key, FlatJsonValue::Type::kNumber, &v); !st.ok()) return st;
      if (!absl::SimpleAtod(v, out)) {
        return absl::InvalidArgumentError(absl::StrFormat("%s: '%s' is not a number", where, v));
      }
      return absl::OkStatus();
    };
    auto boolean = [&](const std::string& key, bool* out) -> absl::Status {
      if (absl::Status st = text_of(key, FlatJsonValue::Type::kBool, &v); !st.ok()) return st;
      *out = v == "true";
      return absl::OkStatus();
    };
    double motion = 0, timesteps = 0;
    for (absl::Status st :
         {text_of("setting", FlatJsonValue::Type::kString, &m.setting), number("motion", &motion),
          number("timesteps", &timesteps), boolean("sphere_valid", &m.sphere_valid),
          boolean("fcl_ran", &m.fcl_ran), boolean("fcl_valid", &m.fcl_valid),
          number("nominal_pair_checks", &m.nominal_pair_checks)}) {
      if (!st.ok()) return st;
    }
    m.motion = static_cast<int>(motion);
    m.timesteps = static_cast<std::size_t>(timesteps);
    for (const bool early : {true, false}) {
      if (early ? !o.early_termination : !o.exhaustive) continue;
      std::vector<MethodRun>& runs = early ? m.early : m.exhaustive;
      for (const ValidationMethod& method : o.methods) {
        MethodRun run;
        double executed = 0, available = 0;
        for (absl::Status st : {number(RunKey(early, method, "seconds"), &run.seconds),
                                boolean(RunKey(early, method, "valid"), &run.valid),
                                number(RunKey(early, method, "executed"), &executed),
                                number(RunKey(early, method, "available"), &available)}) {
          if (!st.ok()) return st;
        }
        run.effort.executed = static_cast<uint64_t>(executed);
        run.effort.available = static_cast<uint64_t>(available);
        runs.push_back(run);
      }
    }
    done[{m.setting, m.motion}] = std::move(m);
  }
  if (!have_header) return absl::InvalidArgumentError(absl::StrFormat("%s: empty", path));
  return done;
}

}  // namespace vamrmp
