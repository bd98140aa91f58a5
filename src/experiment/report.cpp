#include "experiment/report.hpp"

#include <fcntl.h>
#include <nlohmann/json.hpp>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace pidail {

namespace {

const char* learner_title(LearnerConfig::Kind k) {
    switch (k) {
        case LearnerConfig::Kind::bc: return "BC";
        case LearnerConfig::Kind::dqfd: return "DQfD";
        case LearnerConfig::Kind::sqil: return "SQIL";
        case LearnerConfig::Kind::sqil_sac: return "SQIL (SAC)";
        case LearnerConfig::Kind::gail: return "GAIL";
    }
    return "BC";
}

using nlohmann::json;

std::string fixed(double v, int digits = 1) {
    if (std::isnan(v)) return "n/a";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
}

std::string pm(const MeanSe& m, int digits = 1) {
    return fixed(m.mean, digits) + " ± " + fixed(m.se, digits);
}

std::string csv_field(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string out = "\"";
    for (const char ch : s) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    return out + "\"";
}

std::string number(double v) {
    if (std::isnan(v)) return "nan";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

void write_text(const std::string& path, const std::string& text) {
    replace_file_atomically(path, [&](const std::string& tmp) {
        std::ofstream out(tmp, std::ios::binary);
        out << text;
        out.flush();
        if (!out) fail(ErrorKind::io, "cannot write '", tmp, "': ", std::strerror(errno));
    });
}

// Writes every file into a staging folder inside `dir` first and moves
// them into place only once all are on disk, so that a failure while
// writing (a full disk, say) leaves the previous run's set as it was
// instead of a mixture of two runs. Files of `dir` not in the set are left
// alone: `dir` may be a folder the user keeps other things in.
void write_file_set(const std::string& dir, const std::vector<std::pair<std::string, std::string>>& files) {
    // A name taken by something other than a file would fail its move after
    // others had moved: refuse before writing anything.
    for (const auto& f : files) {
        struct stat st {};
        const std::string to = dir + "/" + f.first;
        if (::lstat(to.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
            fail(ErrorKind::io, "'", to, "' exists and is not a file; the results cannot replace it");
        }
    }
    std::string staging = dir + "/.pidail-staging-XXXXXX";
    if (::mkdtemp(&staging[0]) == nullptr) {
        fail(ErrorKind::io, "cannot create a staging folder in '", dir, "': ", std::strerror(errno));
    }
    const auto clean_up = [&] {
        for (const auto& f : files) std::remove((staging + "/" + f.first).c_str());
        ::rmdir(staging.c_str());
    };
    try {
        for (const auto& [name, text] : files) write_text(staging + "/" + name, text);
        for (const auto& f : files) {
            const std::string from = staging + "/" + f.first;
            const std::string to = dir + "/" + f.first;
            if (std::rename(from.c_str(), to.c_str()) != 0) {
                fail(ErrorKind::io, "cannot move '", from, "' to '", to, "': ", std::strerror(errno));
            }
        }
    } catch (...) {
        clean_up();
        throw;
    }
    clean_up();
    // The moves are on disk once the folder is.
    const int folder = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
    if (folder >= 0) {
        ::fsync(folder);
        ::close(folder);
    }
}

void make_directory(const std::string& dir) {
    if (dir.empty()) fail(ErrorKind::invalid_argument, "the output folder is an empty path");
    for (size_t at = 1; at <= dir.size(); ++at) {
        if (at < dir.size() && dir[at] != '/') continue;
        const std::string part = dir.substr(0, at);
        if (::mkdir(part.c_str(), 0777) != 0 && errno != EEXIST) {
            fail(ErrorKind::io, "cannot create the folder '", part, "': ", std::strerror(errno));
        }
    }
    struct stat st {};
    if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
        fail(ErrorKind::io, "'", dir, "' exists and is not a folder");
    }
}

std::string setting_name(const RunRecord& r) {
    return r.baseline() ? "unpruned" : r.clusterer + " / " + r.pruner;
}

}  // namespace

MeanSe mean_se(const std::vector<double>& values) {
    MeanSe m;
    m.n = static_cast<int32_t>(values.size());
    if (values.empty()) {
        m.mean = m.se = std::nan("");
        return m;
    }
    for (const double v : values) m.mean += v;
    m.mean /= static_cast<double>(values.size());
    if (values.size() > 1) {
        double ss = 0.0;
        for (const double v : values) ss += (v - m.mean) * (v - m.mean);
        m.se = std::sqrt(ss / static_cast<double>(values.size() - 1)) / std::sqrt(static_cast<double>(values.size()));
    }
    return m;
}

std::vector<SettingSummary> summarise(const ExperimentResults& results) {
    std::map<uint64_t, const RunRecord*> baselines;
    for (const RunRecord& r : results.runs) {
        if (r.baseline()) baselines[r.seed] = &r;
    }
    std::vector<SettingSummary> out;
    for (const ClustererConfig& k : results.config.clusterers) {
        for (const PrunerConfig& p : results.config.pruners) {
            SettingSummary s;
            s.clusterer = k.name;
            s.pruner = p.name;
            std::vector<double> uf, pf, ub, pb, ua, pa, df, da;
            double kept = 0.0, precision = 0.0, recall = 0.0, f1 = 0.0;
            for (const RunRecord& r : results.runs) {
                if (r.baseline() || r.clusterer != k.name || r.pruner != p.name) continue;
                const auto b = baselines.find(r.seed);
                if (b == baselines.end()) continue;
                const RunRecord& u = *b->second;
                uf.push_back(u.final_return);
                pf.push_back(r.final_return);
                ub.push_back(u.best_return);
                pb.push_back(r.best_return);
                ua.push_back(u.auc);
                pa.push_back(r.auc);
                df.push_back(r.final_return - u.final_return);
                da.push_back(r.auc - u.auc);
                kept += static_cast<double>(r.kept) / static_cast<double>(std::max<int64_t>(1, r.transitions));
                precision += r.quality.precision;
                recall += r.quality.recall;
                f1 += r.quality.f1;
            }
            if (df.empty()) continue;
            const auto n = static_cast<double>(df.size());
            s.unpruned_final = mean_se(uf);
            s.pruned_final = mean_se(pf);
            s.unpruned_best = mean_se(ub);
            s.pruned_best = mean_se(pb);
            s.unpruned_auc = mean_se(ua);
            s.pruned_auc = mean_se(pa);
            s.final_difference = mean_se(df);
            s.auc_difference = mean_se(da);
            s.kept_fraction = kept / n;
            s.precision = precision / n;
            s.recall = recall / n;
            s.f1 = f1 / n;
            const MeanSe& d = s.final_difference;
            if (d.n < 2) {
                s.verdict = "one seed: no verdict";
            } else if (std::isnan(d.mean)) {
                s.verdict = "no data kept";
            } else if (d.mean > 2.0 * d.se) {
                s.verdict = "pruning helps";
            } else if (d.mean < -2.0 * d.se) {
                s.verdict = "pruning hurts";
            } else {
                s.verdict = "no clear difference";
            }
            out.push_back(std::move(s));
        }
    }
    return out;
}

std::string summary_markdown(const ExperimentResults& results) {
    const ExperimentConfig& c = results.config;
    std::ostringstream md;
    md << "# " << c.name << "\n\n";
    md << c.env_id << (c.env_options.empty() ? "" : " (" + c.env_options + ")") << ", " << learner_title(c.learner.kind)
       << ", " << c.seeds.size() << " seeds; " << results.runs.size() << " of " << results.planned << " runs finished"
       << (results.complete ? "" : " (stopped early)") << " in " << fixed(results.seconds, 0) << " s.\n\n";
    md << "Final return: " << c.evaluation.final_episodes
       << " evaluation episodes after training; best and AUC (the learning curve's mean) from " << c.evaluation.episodes
       << "-episode evaluations. Mean ± standard error over seeds; the difference is paired (same seed, same "
          "initial weights). Precision and recall: of the removed transitions against the demonstrator's deviated "
          "steps.\n\n";
    md << "| clusterer | pruner | kept | precision | recall | unpruned final | pruned final | difference | "
          "pruned best | AUC difference | verdict |\n";
    md << "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |\n";
    for (const SettingSummary& s : summarise(results)) {
        md << "| " << s.clusterer << " | " << s.pruner << " | " << fixed(100.0 * s.kept_fraction, 1) << " % | "
           << fixed(s.precision, 2) << " | " << fixed(s.recall, 2) << " | " << pm(s.unpruned_final) << " | "
           << pm(s.pruned_final) << " | " << pm(s.final_difference) << " | " << pm(s.pruned_best) << " | "
           << pm(s.auc_difference) << " | " << s.verdict << " |\n";
    }
    return md.str();
}

void write_experiment_outputs(const ExperimentResults& results, const std::string& dir) {
    make_directory(dir);
    std::vector<std::pair<std::string, std::string>> files;
    files.emplace_back("config.json", experiment_config_json(results.config) + "\n");
    std::ostringstream runs;
    runs << "setting,clusterer,pruner,seed,transitions,kept,precision,recall,f1,final_return,final_stderr,"
            "best_return,auc,seconds\n";
    std::ostringstream curves;
    curves << "setting,seed,step,mean_return\n";
    json j;
    j["name"] = results.config.name;
    j["complete"] = results.complete;
    j["planned_runs"] = results.planned;
    j["seconds"] = results.seconds;
    for (const RunRecord& r : results.runs) {
        const std::string setting = setting_name(r);
        runs << csv_field(setting) << "," << csv_field(r.clusterer) << "," << csv_field(r.pruner) << "," << r.seed
             << "," << r.transitions << "," << r.kept << "," << number(r.quality.precision) << ","
             << number(r.quality.recall) << "," << number(r.quality.f1) << "," << number(r.final_return) << ","
             << number(r.final_stderr) << "," << number(r.best_return) << "," << number(r.auc) << ","
             << number(r.seconds) << "\n";
        for (size_t i = 0; i < r.curve.steps.size(); ++i) {
            curves << csv_field(setting) << "," << r.seed << "," << r.curve.steps[i] << ","
                   << number(r.curve.mean_returns[i]) << "\n";
        }
        j["runs"].push_back(json{{"setting", setting},
                                 {"clusterer", r.clusterer},
                                 {"pruner", r.pruner},
                                 {"seed", r.seed},
                                 {"transitions", r.transitions},
                                 {"kept", r.kept},
                                 {"precision", r.quality.precision},
                                 {"recall", r.quality.recall},
                                 {"f1", r.quality.f1},
                                 {"final_return", std::isnan(r.final_return) ? json() : json(r.final_return)},
                                 {"best_return", std::isnan(r.best_return) ? json() : json(r.best_return)},
                                 {"auc", std::isnan(r.auc) ? json() : json(r.auc)},
                                 {"seconds", r.seconds},
                                 {"curve_steps", r.curve.steps},
                                 {"curve_returns", r.curve.mean_returns}});
    }
    for (const SettingSummary& s : summarise(results)) {
        auto ms = [](const MeanSe& m) { return json{{"mean", m.mean}, {"se", m.se}, {"n", m.n}}; };
        j["summary"].push_back(json{{"clusterer", s.clusterer},
                                    {"pruner", s.pruner},
                                    {"unpruned_final", ms(s.unpruned_final)},
                                    {"pruned_final", ms(s.pruned_final)},
                                    {"unpruned_best", ms(s.unpruned_best)},
                                    {"pruned_best", ms(s.pruned_best)},
                                    {"unpruned_auc", ms(s.unpruned_auc)},
                                    {"pruned_auc", ms(s.pruned_auc)},
                                    {"final_difference", ms(s.final_difference)},
                                    {"auc_difference", ms(s.auc_difference)},
                                    {"kept_fraction", s.kept_fraction},
                                    {"precision", s.precision},
                                    {"recall", s.recall},
                                    {"f1", s.f1},
                                    {"verdict", s.verdict}});
    }
    files.emplace_back("runs.csv", runs.str());
    files.emplace_back("curves.csv", curves.str());
    files.emplace_back("results.json", j.dump(2) + "\n");
    files.emplace_back("summary.md", summary_markdown(results));
    write_file_set(dir, files);
}

}  // namespace pidail
