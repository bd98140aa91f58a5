// D4RL's flat HDF5 files (d4rl/offline_env.py, scripts/generation/*): one row
// per step at the root, cut into episodes by terminals, timeouts or a step
// limit. docs/formats.md, "D4RL HDF5", lists every rule applied here.
#include <algorithm>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "data/hdf5_checks.hpp"
#include "data/hdf5_file.hpp"
#include "data/hdf5_import.hpp"
#include "data/npy.hpp"

namespace pidail {
namespace {

// How a run of rows ends.
enum class RunEnd { terminal, timeout, partial };

struct Run {
    uint64_t begin = 0;
    uint64_t end = 0;  // one past the last row
    RunEnd how = RunEnd::partial;
};

struct D4rlLayout {
    uint64_t rows = 0;
    Hdf5ArrayInfo observations, actions, rewards, terminals;
    bool has_timeouts = false, has_next_observations = false;
    Hdf5ArrayInfo timeouts, next_observations;
};

// The dataset `key`, or false when it is absent and optional.
bool root_array(const Hdf5File& file, const char* key, bool required, bool space_value, Hdf5ArrayInfo* out) {
    std::optional<Hdf5ArrayInfo> info = find_array(file, key, space_value);
    if (info) {
        *out = std::move(*info);
        return true;
    }
    if (!required) return false;
    fail(ErrorKind::format, file.where(), "there is no dataset '", key,
         "'; a D4RL file needs observations, actions, rewards and terminals at the root");
}

// Every array has as many rows as observations.
void expect_observation_rows(const Hdf5File& file, const Hdf5ArrayInfo& info, uint64_t rows) {
    expect_rows(
        file, info, rows,
        " but observations has " + std::to_string(rows) + "; every D4RL array must have the same number of rows");
}

// (N,) or (N, 1), which D4RL's get_dataset squeezes to (N,).
void expect_column(const Hdf5File& file, const Hdf5ArrayInfo& info, uint64_t rows) {
    expect_observation_rows(file, info, rows);
    if (info.dims.size() > 2 || (info.dims.size() == 2 && info.dims[1] != 1)) {
        fail(ErrorKind::format, file.where(), info.name, " has shape ", describe_shape(info.dims), "; expected (", rows,
             ",) or (", rows, ", 1)");
    }
}

D4rlLayout describe(const Hdf5File& file) {
    D4rlLayout d;
    root_array(file, "observations", true, true, &d.observations);
    root_array(file, "actions", true, true, &d.actions);
    root_array(file, "rewards", true, false, &d.rewards);
    root_array(file, "terminals", true, false, &d.terminals);
    d.has_timeouts = root_array(file, "timeouts", false, false, &d.timeouts);
    d.has_next_observations = root_array(file, "next_observations", false, true, &d.next_observations);
    if (d.observations.dims.empty()) {
        fail(ErrorKind::format, file.where(), "observations is a scalar; expected shape (N, obs_dim)");
    }
    d.rows = d.observations.dims[0];
    if (d.rows == 0) fail(ErrorKind::format, file.where(), "observations has no rows; the file holds no steps");
    expect_observation_rows(file, d.actions, d.rows);
    expect_column(file, d.rewards, d.rows);
    expect_column(file, d.terminals, d.rows);
    if (d.has_timeouts) expect_column(file, d.timeouts, d.rows);
    if (d.has_next_observations && d.next_observations.dims != d.observations.dims) {
        fail(ErrorKind::format, file.where(), "next_observations has shape ", describe_shape(d.next_observations.dims),
             " but observations has ", describe_shape(d.observations.dims));
    }
    require_numeric(file, {&d.observations, &d.actions, &d.rewards});
    if (d.has_next_observations) require_numeric(file, {&d.next_observations});
    return d;
}

// Splits the rows into runs: a run ends at a row whose terminal or timeout
// flag is set (terminal wins when both are), after `max_steps` rows when the
// file has no timeouts and the limit is on, or at the last row.
std::vector<Run> split_runs(const std::vector<uint8_t>& terminals, const std::vector<uint8_t>& timeouts,
                            int64_t max_steps) {
    std::vector<Run> runs;
    const uint64_t n = terminals.size();
    const bool step_limit = timeouts.empty() && max_steps > 0;
    uint64_t begin = 0;
    for (uint64_t i = 0; i < n; ++i) {
        RunEnd how;
        if (terminals[i]) {
            how = RunEnd::terminal;
        } else if (!timeouts.empty() && timeouts[i]) {
            how = RunEnd::timeout;
        } else if (step_limit && i - begin + 1 == static_cast<uint64_t>(max_steps)) {
            how = RunEnd::timeout;
        } else if (i + 1 == n) {
            how = RunEnd::partial;
        } else {
            continue;
        }
        runs.push_back(Run{begin, i + 1, how});
        begin = i + 1;
    }
    return runs;
}

// Rows of `run` that become transitions. With stored next observations,
// all of them. Without, a row's successor is the next row; a terminal row
// keeps its own observation as successor (the state is terminal, so no
// learner looks at it), and the last row of a timeout or partial run has no
// successor in the episode and is dropped.
uint64_t kept_rows(const Run& run, bool stored_next) {
    const uint64_t length = run.end - run.begin;
    return stored_next || run.how == RunEnd::terminal ? length : length - 1;
}

void read_actions(const Hdf5File& file, const Hdf5ArrayInfo& info, DatasetShape* shape, DatasetColumns* c) {
    if (shape->kind == ActionKind::continuous) {
        c->continuous_actions.resize(info.elements);
        file.read_floats(info, c->continuous_actions.data());
        require_finite(file, info, c->continuous_actions.data());
        return;
    }
    c->discrete_actions.resize(info.elements);
    // Integer actions are Discrete with as many actions as the file uses.
    shape->action_count = read_uncounted_actions(file, info, "", c->discrete_actions.data());
}

}  // namespace

Dataset load_d4rl(const std::string& path, const LoadOptions& options) {
    if (options.max_episode_steps < 0) {
        fail(ErrorKind::invalid_argument, "max_episode_steps is ", options.max_episode_steps, "; it must be >= 0");
    }
    const Hdf5File file(path);
    const D4rlLayout d = describe(file);
    const uint64_t n = d.rows;

    DatasetShape shape;
    shape.obs_dim = row_width(file, d.observations);
    if (d.actions.is_integral() && d.actions.dims.size() == 1) {
        shape.kind = ActionKind::discrete;
        shape.action_count = 1;  // counted once the actions are read; no effect on the byte size
    } else {
        shape.kind = ActionKind::continuous;
        shape.action_dim = row_width(file, d.actions);
        shape.action_count = 0;
    }
    // Every row may become a transition: plan for all of them before the
    // first array is read.
    check_memory_plan(options, shape, n, file.path().c_str());

    std::vector<uint8_t> terminals(n), timeouts;
    file.read_flags(d.terminals, terminals.data());
    if (d.has_timeouts) {
        timeouts.resize(n);
        file.read_flags(d.timeouts, timeouts.data());
    }
    const std::vector<Run> runs = split_runs(terminals, timeouts, options.max_episode_steps);
    uint64_t transitions = 0;
    for (const Run& run : runs) transitions += kept_rows(run, d.has_next_observations);
    if (transitions == 0) {
        fail(ErrorKind::format, file.where(),
             "no transition remains: every episode is a single row without a "
             "successor observation");
    }

    const uint64_t dim = static_cast<uint64_t>(shape.obs_dim);
    DatasetColumns c;
    c.obs.resize(d.observations.elements);
    file.read_floats(d.observations, c.obs.data());
    require_finite(file, d.observations, c.obs.data());
    c.next_obs.resize(d.observations.elements);
    if (d.has_next_observations) {
        file.read_floats(d.next_observations, c.next_obs.data());
        require_finite(file, d.next_observations, c.next_obs.data());
    }
    read_actions(file, d.actions, &shape, &c);
    c.rewards.resize(n);
    file.read_floats(d.rewards, c.rewards.data());
    require_finite(file, d.rewards, c.rewards.data());

    // Compact the kept rows to the front, in place: row `row` moves to
    // `out` <= row, so the rows still to be read (row and row + 1) are intact.
    const uint64_t action_dim = shape.kind == ActionKind::continuous ? static_cast<uint64_t>(shape.action_dim) : 1;
    c.terminated.assign(transitions, 0);
    c.truncated.assign(transitions, 0);
    c.episode.resize(transitions);
    c.step.resize(transitions);
    c.demonstrator.assign(transitions, 0);
    uint64_t out = 0;
    int64_t episode = 0;
    for (const Run& run : runs) {
        const uint64_t keep = kept_rows(run, d.has_next_observations);
        if (keep == 0) continue;  // a lone row without a successor: nothing to learn from
        for (uint64_t k = 0; k < keep; ++k) {
            const uint64_t row = run.begin + k;
            if (!d.has_next_observations) {
                const uint64_t successor = row + 1 < run.end ? row + 1 : row;
                std::copy_n(c.obs.begin() + static_cast<std::ptrdiff_t>(successor * dim), dim,
                            c.next_obs.begin() + static_cast<std::ptrdiff_t>(out * dim));
            } else if (out != row) {
                std::copy_n(c.next_obs.begin() + static_cast<std::ptrdiff_t>(row * dim), dim,
                            c.next_obs.begin() + static_cast<std::ptrdiff_t>(out * dim));
            }
            if (out != row) {
                std::copy_n(c.obs.begin() + static_cast<std::ptrdiff_t>(row * dim), dim,
                            c.obs.begin() + static_cast<std::ptrdiff_t>(out * dim));
                if (shape.kind == ActionKind::discrete) {
                    c.discrete_actions[out] = c.discrete_actions[row];
                } else {
                    std::copy_n(c.continuous_actions.begin() + static_cast<std::ptrdiff_t>(row * action_dim),
                                action_dim,
                                c.continuous_actions.begin() + static_cast<std::ptrdiff_t>(out * action_dim));
                }
                c.rewards[out] = c.rewards[row];
            }
            c.episode[out] = episode;
            c.step[out] = static_cast<int64_t>(k);
            ++out;
        }
        (run.how == RunEnd::terminal ? c.terminated : c.truncated)[out - 1] = 1;
        ++episode;
    }
    c.obs.resize(transitions * dim);
    c.next_obs.resize(transitions * dim);
    if (shape.kind == ActionKind::discrete) {
        c.discrete_actions.resize(transitions);
    } else {
        c.continuous_actions.resize(transitions * action_dim);
    }
    c.rewards.resize(transitions);
    return with_file_context(file, "", [&] { return Dataset(shape, std::move(c), false, ErrorKind::format); });
}

}  // namespace pidail
