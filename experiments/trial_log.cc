#include "experiments/trial_log.h"

#include <set>
#include <utility>

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "absl/strings/strip.h"

namespace vamrmp {
namespace {

constexpr char kTimeLimitPrefix[] = "time_limit.";

std::string HeaderJson(const TrialLogHeader& h) {
  std::string out = absl::StrFormat(
      "{\"record\": \"sweep\", \"experiment\": \"planner_benchmark\", \"sweep_id\": %s, "
      "\"sweep\": %s, \"shard_index\": %d, \"shard_count\": %d, \"trials_in_sweep\": %d",
      JsonString(h.sweep_id), JsonString(h.sweep), h.shard_index, h.shard_count, h.trials_in_sweep);
  for (const auto& [label, limit] : h.time_limits) {
    absl::StrAppend(&out, ", ", JsonString(absl::StrCat(kTimeLimitPrefix, label)), ": ",
                    JsonNumber(limit));
  }
  return out + "}";
}

// Typed access to the fields of one record; errors name the file and line.
class Fields {
 public:
  Fields(const FlatJsonObject& o, std::string where) : o_(o), where_(std::move(where)) {}

  absl::Status String(const std::string& key, std::string* out) const {
    const FlatJsonValue* v = Find(key);
    if (v == nullptr || v->type != FlatJsonValue::Type::kString) return Bad(key, "a string");
    *out = v->text;
    return absl::OkStatus();
  }
  absl::Status Bool(const std::string& key, bool* out) const {
    const FlatJsonValue* v = Find(key);
    if (v == nullptr || v->type != FlatJsonValue::Type::kBool) return Bad(key, "true or false");
    *out = v->text == "true";
    return absl::OkStatus();
  }
  absl::Status Double(const std::string& key, double* out) const {
    const FlatJsonValue* v = Find(key);
    if (v != nullptr && v->type == FlatJsonValue::Type::kNull) {
      *out = NAN;
      return absl::OkStatus();
    }
    if (v == nullptr || v->type != FlatJsonValue::Type::kNumber ||
        !absl::SimpleAtod(v->text, out)) {
      return Bad(key, "a number");
    }
    return absl::OkStatus();
  }
  template <class Int>
  absl::Status Integer(const std::string& key, Int* out) const {
    const FlatJsonValue* v = Find(key);
    if (v == nullptr || v->type != FlatJsonValue::Type::kNumber ||
        !absl::SimpleAtoi(v->text, out)) {
      return Bad(key, "an integer");
    }
    return absl::OkStatus();
  }

 private:
  const FlatJsonValue* Find(const std::string& key) const {
    auto it = o_.find(key);
    return it == o_.end() ? nullptr : &it->second;
  }
  absl::Status Bad(const std::string& key, const char* what) const {
    return absl::InvalidArgumentError(
        absl::StrFormat("%s: field '%s' is missing or not %s", where_, key, what));
  }
  const FlatJsonObject& o_;
  std::string where_;
};

absl::Status ParseHeader(const FlatJsonObject& o, const std::string& where, TrialLogHeader* h) {
  const Fields f(o, where);
  std::string experiment;
  if (absl::Status s = f.String("experiment", &experiment); !s.ok()) return s;
  if (experiment != "planner_benchmark") {
    return absl::InvalidArgumentError(
        absl::StrFormat("%s: a log of '%s', not of planner_benchmark", where, experiment));
  }
  for (absl::Status s :
       {f.String("sweep_id", &h->sweep_id), f.String("sweep", &h->sweep),
        f.Integer("shard_index", &h->shard_index), f.Integer("shard_count", &h->shard_count),
        f.Integer("trials_in_sweep", &h->trials_in_sweep)}) {
    if (!s.ok()) return s;
  }
  for (const auto& [key, value] : o) {
    if (!absl::StartsWith(key, kTimeLimitPrefix)) continue;
    double limit = 0;
    if (absl::Status s = f.Double(key, &limit); !s.ok()) return s;
    h->time_limits[key.substr(sizeof(kTimeLimitPrefix) - 1)] = limit;
  }
  return absl::OkStatus();
}

absl::Status ParseTrial(const FlatJsonObject& o, const std::string& where, PlannerTrial* t) {
  const Fields f(o, where);
  for (absl::Status s :
       {f.String("planner", &t->planner), f.String("scenario", &t->scenario),
        f.String("backend", &t->backend), f.Integer("task", &t->task), f.Integer("seed", &t->seed),
        f.Bool("solved", &t->solved), f.Bool("checked", &t->checked),
        f.Double("wall_s", &t->wall_seconds), f.Double("mv_ffc_s", &t->mv_ffc_seconds),
        f.Double("primitive_s", &t->primitive_seconds), f.Integer("iterations", &t->iterations),
        f.Integer("nodes", &t->nodes), f.Integer("primitive_calls", &t->primitive_calls),
        f.Integer("path_timesteps", &t->path_timesteps), f.Double("path_length", &t->path_length),
        f.String("status", &t->status)}) {
    if (!s.ok()) return s;
  }
  // Optional (planner_benchmark --certify): true, false or null.
  if (auto c = o.find("certified");
      c != o.end() && c->second.type == FlatJsonValue::Type::kBool) {
    t->certified = c->second.text == "true";
  }
  return absl::OkStatus();
}

void AddUnique(const std::string& note, std::set<std::string>* seen,
               std::vector<std::string>* notes) {
  if (seen->insert(note).second) notes->push_back(note);
}

}  // namespace

absl::StatusOr<TrialLogHeader> TrialLogHeaderFor(const PlannerBenchmarkOptions& o) {
  absl::StatusOr<TrialList> list = ListTrials(o);
  if (!list.ok()) return list.status();
  TrialLogHeader h;
  h.sweep_id = SweepId(o);
  h.sweep = SweepDescription(o);
  h.shard_index = o.shard_index;
  h.shard_count = o.shard_count;
  h.trials_in_sweep = list->trials.size();
  for (const ScenarioSpec& spec : o.scenarios) {
    absl::StatusOr<Scenario> s = MakeScenario(spec);
    if (!s.ok()) return s.status();
    h.time_limits[s->label] = o.time_limit.at(spec.name);
  }
  return h;
}

absl::StatusOr<TrialLog> ReadTrialLog(const std::string& path) {
  absl::StatusOr<std::string> text = ReadWholeFile(path);
  if (!text.ok()) return text.status();
  TrialLog log;
  log.path = path;
  const std::vector<absl::string_view> lines = absl::StrSplit(*text, '\n');
  // A file that ends in '\n' splits into a last empty piece; a last piece
  // that is not empty was cut off mid-write.
  bool have_header = false;
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const bool last = k + 1 == lines.size();
    if (lines[k].empty()) {
      if (last) break;
      continue;
    }
    const std::string where = absl::StrFormat("%s line %d", path, k + 1);
    absl::StatusOr<FlatJsonObject> o = ParseFlatJsonObject(lines[k]);
    if (!o.ok() && last && have_header) {
      log.truncated = true;
      break;
    }
    if (!o.ok()) return absl::InvalidArgumentError(absl::StrCat(where, ": ", o.status().message()));
    std::string record;
    if (absl::Status s = Fields(*o, where).String("record", &record); !s.ok()) return s;
    if (!have_header) {
      if (record != "sweep") {
        return absl::InvalidArgumentError(
            absl::StrFormat("%s: the first record is '%s', not the sweep header", where, record));
      }
      if (absl::Status s = ParseHeader(*o, where, &log.header); !s.ok()) return s;
      have_header = true;
    } else if (record == "trial") {
      PlannerTrial t;
      if (absl::Status s = ParseTrial(*o, where, &t); !s.ok()) return s;
      log.trials.push_back(std::move(t));
    } else if (record == "note") {
      std::string note;
      if (absl::Status s = Fields(*o, where).String("text", &note); !s.ok()) return s;
      log.notes.push_back(std::move(note));
    } else {
      return absl::InvalidArgumentError(absl::StrFormat("%s: unknown record '%s'", where, record));
    }
  }
  if (!have_header) {
    return absl::InvalidArgumentError(absl::StrFormat("%s: empty, no sweep header", path));
  }
  return log;
}

absl::StatusOr<TrialLog> ReadPlannerTrialsJson(const std::string& path) {
  absl::StatusOr<std::string> text = ReadWholeFile(path);
  if (!text.ok()) return text.status();
  TrialLog log;
  log.path = path;
  bool in_trials = false, have_sweep = false;
  const std::vector<absl::string_view> lines = absl::StrSplit(*text, '\n');
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const std::string where = absl::StrFormat("%s line %d", path, k + 1);
    absl::string_view line = absl::StripAsciiWhitespace(lines[k]);
    absl::ConsumeSuffix(&line, ",");
    if (in_trials) {
      if (line == "]") {
        in_trials = false;
        continue;
      }
      absl::StatusOr<FlatJsonObject> o = ParseFlatJsonObject(line);
      if (!o.ok()) {
        return absl::InvalidArgumentError(absl::StrCat(where, ": ", o.status().message()));
      }
      PlannerTrial t;
      if (absl::Status s = ParseTrial(*o, where, &t); !s.ok()) return s;
      log.trials.push_back(std::move(t));
    } else if (absl::StartsWith(line, "\"trials\": [")) {
      in_trials = true;
    } else if (absl::StartsWith(line, "\"sweep_id\":") || absl::StartsWith(line, "\"sweep\":")) {
      absl::StatusOr<FlatJsonObject> o = ParseFlatJsonObject(absl::StrCat("{", line, "}"));
      if (!o.ok()) {
        return absl::InvalidArgumentError(absl::StrCat(where, ": ", o.status().message()));
      }
      const Fields f(*o, where);
      if (o->count("sweep_id")) {
        if (absl::Status s = f.String("sweep_id", &log.header.sweep_id); !s.ok()) return s;
      } else {
        if (absl::Status s = f.String("sweep", &log.header.sweep); !s.ok()) return s;
        have_sweep = true;
      }
    } else if (absl::StartsWith(line, "\"time_limits\": {")) {
      absl::string_view inner = line.substr(std::string("\"time_limits\": ").size());
      absl::StatusOr<FlatJsonObject> o = ParseFlatJsonObject(inner);
      if (!o.ok()) {
        return absl::InvalidArgumentError(absl::StrCat(where, ": ", o.status().message()));
      }
      for (const auto& [label, value] : *o) {
        double limit = 0;
        if (value.type != FlatJsonValue::Type::kNumber || !absl::SimpleAtod(value.text, &limit)) {
          return absl::InvalidArgumentError(
              absl::StrFormat("%s: time limit of '%s' is not a number", where, label));
        }
        log.header.time_limits[label] = limit;
      }
    }
  }
  if (!have_sweep) {
    return absl::InvalidArgumentError(
        absl::StrFormat("%s: no \"sweep\" field: not a planner benchmark --json file", path));
  }
  return log;
}

absl::StatusOr<TrialLog> ReadResultFile(const std::string& path) {
  if (absl::EndsWith(path, ".jsonl")) return ReadTrialLog(path);
  if (absl::EndsWith(path, ".json")) return ReadPlannerTrialsJson(path);
  return absl::InvalidArgumentError(absl::StrFormat(
      "'%s': expected a trial log (.jsonl, --output) or a results file (.json, --json)", path));
}

absl::StatusOr<std::unique_ptr<TrialLogWriter>> TrialLogWriter::Open(const std::string& path,
                                                                     const TrialLogHeader& header,
                                                                     bool resume,
                                                                     TrialLog* previous) {
  std::unique_ptr<TrialLogWriter> w(new TrialLogWriter());
  *previous = TrialLog();
  absl::StatusOr<TrialLog> old = ReadTrialLog(path);
  if (old.ok() || old.status().code() != absl::StatusCode::kNotFound) {
    if (!resume) {
      return absl::FailedPreconditionError(
          absl::StrFormat("'%s' exists: pass --resume to continue that run, or remove it", path));
    }
    if (!old.ok()) return old.status();
    const TrialLogHeader& h = old->header;
    if (h.sweep_id != header.sweep_id || h.shard_index != header.shard_index ||
        h.shard_count != header.shard_count) {
      return absl::FailedPreconditionError(absl::StrFormat(
          "cannot resume '%s': it holds sweep %s shard %d of %d (%s), this run is sweep %s shard "
          "%d of %d (%s)",
          path, h.sweep_id, h.shard_index, h.shard_count, h.sweep, header.sweep_id,
          header.shard_index, header.shard_count, header.sweep));
    }
    *previous = *std::move(old);
  }
  // (Re)write the header and every complete record, then append.
  if (absl::Status s = w->file_.Open(path); !s.ok()) return s;
  if (absl::Status s = w->file_.Line(HeaderJson(header)); !s.ok()) return s;
  for (const std::string& note : previous->notes) {
    if (absl::Status s = w->AddNote(note); !s.ok()) return s;
  }
  for (const PlannerTrial& t : previous->trials) {
    if (absl::Status s = w->Add(t); !s.ok()) return s;
  }
  return w;
}

absl::Status TrialLogWriter::Add(const PlannerTrial& trial) {
  // PlannerTrialJson's object with the record type first.
  return file_.Line(absl::StrCat("{\"record\": \"trial\", ", PlannerTrialJson(trial).substr(1)));
}

absl::Status TrialLogWriter::AddNote(const std::string& text) {
  return file_.Line(absl::StrCat("{\"record\": \"note\", \"text\": ", JsonString(text), "}"));
}

absl::StatusOr<PlannerBenchmarkResult> MergeTrialLogs(const std::vector<std::string>& paths) {
  if (paths.empty()) return absl::InvalidArgumentError("no trial logs to merge");
  PlannerBenchmarkResult merged;
  std::map<std::string, std::string> trial_file;  // key -> file that holds it
  std::map<int, std::string> shard_file;
  std::set<std::string> seen_notes;
  std::string first_path;
  int shard_count = 0;
  for (const std::string& path : paths) {
    absl::StatusOr<TrialLog> log = ReadTrialLog(path);
    if (!log.ok()) return log.status();
    const TrialLogHeader& h = log->header;
    if (first_path.empty()) {
      first_path = path;
      merged.sweep_id = h.sweep_id;
      merged.sweep = h.sweep;
      merged.trials_in_sweep = h.trials_in_sweep;
      shard_count = h.shard_count;
    } else if (h.sweep_id != merged.sweep_id || h.shard_count != shard_count) {
      return absl::FailedPreconditionError(absl::StrFormat(
          "'%s' and '%s' are shards of different sweeps (%s: %s, %d shards; %s: %s, %d shards): "
          "merge only the shards of one sweep",
          first_path, path, first_path, merged.sweep, shard_count, path, h.sweep, h.shard_count));
    }
    if (auto [it, fresh] = shard_file.emplace(h.shard_index, path); !fresh) {
      return absl::FailedPreconditionError(
          absl::StrFormat("'%s' and '%s' both hold shard %d of sweep %s", it->second, path,
                          h.shard_index, h.sweep_id));
    }
    for (const auto& [label, limit] : h.time_limits) merged.time_limits[label] = limit;
    for (const std::string& note : log->notes) AddUnique(note, &seen_notes, &merged.notes);
    if (log->truncated) {
      AddUnique(
          absl::StrFormat("%s: the last line was cut off (an interrupted run) and dropped", path),
          &seen_notes, &merged.notes);
    }
    for (PlannerTrial& t : log->trials) {
      if (auto [it, fresh] = trial_file.emplace(t.Key(), path); !fresh) {
        return absl::FailedPreconditionError(absl::StrFormat(
            "trial %s is in '%s' and in '%s': a trial may be in one shard file only", t.Key(),
            it->second, path));
      }
      if (absl::StartsWith(t.status, "CHECK FAILED")) {
        AddUnique(CheckFailureNote(t), &seen_notes, &merged.notes);
      }
      merged.wall_seconds += t.wall_seconds;
      merged.trials.push_back(std::move(t));
    }
  }
  if (merged.trials.size() != merged.trials_in_sweep) {
    std::vector<std::string> missing;
    for (int k = 0; k < shard_count; ++k) {
      if (!shard_file.count(k)) missing.push_back(absl::StrCat(k));
    }
    merged.notes.push_back(absl::StrFormat(
        "%d of the sweep's %d trials are present (shards missing: %s)", merged.trials.size(),
        merged.trials_in_sweep,
        missing.empty() ? "none; some shards are unfinished" : absl::StrJoin(missing, ", ")));
  }
  return merged;
}

}  // namespace vamrmp
