// Minari's HDF5 storage (minari/dataset/_storages/hdf5_storage.py): one root
// group per episode, episode_<i>, holding observations (T+1 rows, the reset
// observation first), actions, rewards, terminations and truncations (T rows
// each). docs/formats.md, "Minari HDF5", lists every rule applied here.
#include <algorithm>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/checked_math.hpp"
#include "core/error.hpp"
#include "core/file_status.hpp"
#include "data/hdf5_checks.hpp"
#include "data/hdf5_file.hpp"
#include "data/hdf5_import.hpp"
#include "data/minari_metadata.hpp"
#include "data/npy.hpp"

namespace pidail {
namespace {

constexpr char kEpisodePrefix[] = "episode_";

struct EpisodeGroup {
    uint64_t number = 0;
    std::string name;
};

// Whether `name` is episode_<digits>.
bool is_episode_name(const std::string& name) {
    const size_t prefix = std::strlen(kEpisodePrefix);
    if (name.size() <= prefix || name.compare(0, prefix, kEpisodePrefix) != 0) return false;
    return std::all_of(name.begin() + static_cast<std::ptrdiff_t>(prefix), name.end(),
                       [](char c) { return c >= '0' && c <= '9'; });
}

// The root's episode groups in numeric order of i: episode_10 comes after
// episode_9, whatever the lexical or creation order.
std::vector<EpisodeGroup> episode_groups(const Hdf5File& file) {
    std::vector<EpisodeGroup> groups;
    for (const std::string& name : file.root_names()) {
        if (!is_episode_name(name)) continue;  // other root members are not episodes
        EpisodeGroup g;
        g.name = name;
        for (size_t i = std::strlen(kEpisodePrefix); i < name.size(); ++i) {
            const uint64_t digit = static_cast<uint64_t>(name[i] - '0');
            if (g.number > (std::numeric_limits<uint64_t>::max() - digit) / 10) {
                fail(ErrorKind::format, file.where(), "the episode number of '", name, "' is too large");
            }
            g.number = g.number * 10 + digit;
        }
        if (file.kind_of(name) != Hdf5NodeKind::group) {
            fail(ErrorKind::format, file.where(), "'", name, "' is not a group; Minari stores each episode as a group");
        }
        groups.push_back(std::move(g));
    }
    std::sort(groups.begin(), groups.end(),
              [](const EpisodeGroup& a, const EpisodeGroup& b) { return a.number < b.number; });
    for (size_t i = 1; i < groups.size(); ++i) {
        if (groups[i].number == groups[i - 1].number) {
            fail(ErrorKind::format, file.where(), "'", groups[i - 1].name, "' and '", groups[i].name,
                 "' both claim episode number ", groups[i].number);
        }
    }
    return groups;
}

// Where the HDF5 file is and which metadata.json describes it.
struct MinariSource {
    std::string hdf5_path;
    std::string metadata_path;
};

MinariSource resolve_source(const std::string& path) {
    MinariSource source;
    if (!is_directory(path)) {
        source.hdf5_path = path;
    } else {
        for (const char* candidate : {"/data/main_data.hdf5", "/main_data.hdf5"}) {
            if (path_exists(path + candidate)) {
                source.hdf5_path = path + candidate;
                break;
            }
        }
        if (source.hdf5_path.empty()) {
            // A Minari folder of another storage format says so in its metadata.
            const MinariMetadata meta = read_minari_metadata(path + "/data/metadata.json");
            if (meta.present && !meta.data_format.empty() && meta.data_format != "hdf5") {
                fail(ErrorKind::unsupported, "'", path, "' stores its episodes as ", meta.data_format, " (", meta.path,
                     "); pidail reads only Minari's hdf5 storage");
            }
            fail(ErrorKind::not_found, "'", path, "' holds neither data/main_data.hdf5 nor main_data.hdf5");
        }
    }
    source.metadata_path = parent_directory(source.hdf5_path) + "/metadata.json";
    return source;
}

// The arrays of one episode, described but not yet read.
struct EpisodeLayout {
    std::string group;
    uint64_t steps = 0;
    Hdf5ArrayInfo observations, actions, rewards, terminations, truncations;
};

Hdf5ArrayInfo episode_array(const Hdf5File& file, const std::string& group, const char* key, bool space_value) {
    std::optional<Hdf5ArrayInfo> info = find_array(file, group + "/" + key, space_value);
    if (!info) fail(ErrorKind::format, file.where(), group, " has no '", key, "' dataset");
    return std::move(*info);
}

// The end of a row-count message, e.g. "; expected T+1 = 6": `rule` is how
// the key's rows follow from the episode's steps.
std::string expected_rows(const char* rule, uint64_t rows) {
    return std::string("; expected ") + rule + " = " + std::to_string(rows);
}

void expect_vector(const Hdf5File& file, const Hdf5ArrayInfo& info, uint64_t steps) {
    expect_rows(file, info, steps, expected_rows("T", steps));
    if (info.dims.size() != 1) {
        fail(ErrorKind::format, file.where(), info.name, " has shape ", describe_shape(info.dims), "; expected (",
             steps, ",)");
    }
}

EpisodeLayout describe_episode(const Hdf5File& file, const EpisodeGroup& group) {
    EpisodeLayout e;
    e.group = group.name;
    e.observations = episode_array(file, group.name, "observations", true);
    e.actions = episode_array(file, group.name, "actions", true);
    e.rewards = episode_array(file, group.name, "rewards", false);
    e.terminations = episode_array(file, group.name, "terminations", false);
    e.truncations = episode_array(file, group.name, "truncations", false);
    if (e.actions.dims.empty()) {
        fail(ErrorKind::format, file.where(), e.actions.name, " is a scalar; expected one row per step");
    }
    e.steps = e.actions.dims[0];
    if (e.steps == 0) {
        // d3rlpy crashes on such episodes; nothing can be learnt from them.
        fail(ErrorKind::format, file.where(), group.name, " has 0 steps (", e.actions.name,
             " has no rows); every episode needs at least one step");
    }
    expect_rows(file, e.observations, e.steps + 1, expected_rows("T+1", e.steps + 1));
    expect_vector(file, e.rewards, e.steps);
    expect_vector(file, e.terminations, e.steps);
    expect_vector(file, e.truncations, e.steps);
    require_numeric(file, {&e.observations, &e.actions, &e.rewards});
    return e;
}

bool same_trailing_dims(const Hdf5ArrayInfo& a, const Hdf5ArrayInfo& b) {
    return a.dims.size() == b.dims.size() && std::equal(a.dims.begin() + 1, a.dims.end(), b.dims.begin() + 1);
}

uint64_t product(const std::vector<int64_t>& shape) {
    uint64_t n = 1;
    for (const int64_t d : shape) {
        if (!checked_mul(n, static_cast<uint64_t>(d), &n)) return std::numeric_limits<uint64_t>::max();
    }
    return n;
}

bool is_composite(const std::string& type) {
    return type == "Dict" || type == "Tuple" || type == "Sequence" || type == "Graph" || type == "OneOf";
}

// How the episodes' actions become our action column.
struct ActionPlan {
    DatasetShape shape;
    bool count_from_data = false;  // Discrete without metadata: max + 1
    int64_t start = 0;             // subtracted from stored Discrete actions
};

ActionPlan plan_shape(const Hdf5File& file, const MinariMetadata& meta, const EpisodeLayout& first) {
    const MinariSpace& obs_space = meta.observation_space;
    if (!obs_space.absent) {
        if (is_composite(obs_space.type)) {
            fail(ErrorKind::unsupported, "'", meta.path, "': the observation space is ", obs_space.type,
                 "; pidail reads flat arrays only: flatten the space first (e.g. "
                 "gymnasium.wrappers.FlattenObservation) and save the dataset again");
        }
        if (obs_space.type == "Text") {
            fail(ErrorKind::unsupported, "'", meta.path,
                 "': the observation space is Text; only numeric spaces are read");
        }
        if (obs_space.type == "Box" && !obs_space.shape.empty() &&
            product(obs_space.shape) != first.observations.row_elements()) {
            fail(ErrorKind::format, file.where(), first.observations.name, " has shape ",
                 describe_shape(first.observations.dims), ", which disagrees with the observation space's shape in '",
                 meta.path, "'");
        }
    }
    ActionPlan plan;
    plan.shape.obs_dim = row_width(file, first.observations);
    const MinariSpace& space = meta.action_space;
    const Hdf5ArrayInfo& actions = first.actions;
    const bool integer_vector = actions.is_integral() && actions.dims.size() == 1;
    if (space.absent) {
        // No metadata.json (or no action_space in it): integer (T,) actions
        // are Discrete with as many actions as the file uses, anything else
        // is a continuous vector.
        if (integer_vector) {
            plan.shape.kind = ActionKind::discrete;
            plan.count_from_data = true;
            return plan;
        }
        plan.shape.kind = ActionKind::continuous;
        plan.shape.action_dim = row_width(file, actions);
        return plan;
    }
    if (space.type == "Discrete") {
        if (!integer_vector) {
            fail(ErrorKind::format, file.where(), actions.name, " has shape ", describe_shape(actions.dims), " of ",
                 actions.dtype, "; a Discrete action space (", meta.path, ") stores integers of shape (T,)");
        }
        if (space.n > kMaxDatasetDim) {
            fail(ErrorKind::unsupported, "'", meta.path, "': the action space is Discrete(", space.n, "); at most ",
                 kMaxDatasetDim, " actions are supported");
        }
        plan.shape.kind = ActionKind::discrete;
        plan.shape.action_count = static_cast<int32_t>(space.n);
        plan.start = space.start;
        return plan;
    }
    if (space.type == "Box") {
        plan.shape.kind = ActionKind::continuous;
        plan.shape.action_dim = row_width(file, actions);
        if (!space.shape.empty() && product(space.shape) != actions.row_elements()) {
            fail(ErrorKind::format, file.where(), actions.name, " has shape ", describe_shape(actions.dims),
                 ", which disagrees with the action space's shape in '", meta.path, "'");
        }
        return plan;
    }
    fail(ErrorKind::unsupported, "'", meta.path, "': the action space is ", space.type,
         "; pidail reads Discrete and Box action spaces only",
         is_composite(space.type) ? " (flatten the space first and save the dataset again)" : "");
}

// Discrete actions without metadata: the count is the largest action + 1.
int32_t count_actions(const Hdf5File& file, const std::vector<EpisodeLayout>& episodes) {
    int32_t count = 1;
    for (const EpisodeLayout& e : episodes) {
        count = std::max(
            count, read_uncounted_actions(file, e.actions, "without an action space in metadata.json, ", nullptr));
    }
    return count;
}

std::vector<int32_t> read_discrete_actions(const Hdf5File& file, const EpisodeLayout& e, const ActionPlan& plan) {
    std::vector<int32_t> actions(e.steps);
    const int64_t count = plan.shape.action_count;
    file.visit_integers(e.actions, [&](const int64_t* values, uint64_t first, uint64_t n) {
        for (uint64_t i = 0; i < n; ++i) {
            // The offset from start, computed in unsigned arithmetic: any
            // start and value from the file give a defined result, and a
            // value below start wraps to a huge offset that fails the test.
            const uint64_t offset = static_cast<uint64_t>(values[i]) - static_cast<uint64_t>(plan.start);
            if (offset >= static_cast<uint64_t>(count)) {
                fail(ErrorKind::format, file.where(), Hdf5File::element_name(e.actions, first + i), " is ", values[i],
                     "; the action space Discrete(n=", count, ", start=", plan.start, ") holds the ", count,
                     " values from ", plan.start);
            }
            actions[first + i] = static_cast<int32_t>(offset);
        }
    });
    return actions;
}

void add_episode(const Hdf5File& file, const EpisodeLayout& e, const ActionPlan& plan, Dataset* ds) {
    const uint64_t steps = e.steps;
    std::vector<float> obs(e.observations.elements);
    file.read_floats(e.observations, obs.data());
    require_finite(file, e.observations, obs.data());

    EpisodeInput in;
    in.steps = static_cast<int64_t>(steps);
    in.obs = obs.data();
    std::vector<int32_t> discrete;
    std::vector<float> continuous;
    if (plan.shape.kind == ActionKind::discrete) {
        discrete = read_discrete_actions(file, e, plan);
        in.discrete_actions = discrete.data();
    } else {
        continuous.resize(e.actions.elements);
        file.read_floats(e.actions, continuous.data());
        require_finite(file, e.actions, continuous.data());
        in.continuous_actions = continuous.data();
    }
    std::vector<float> rewards(steps);
    file.read_floats(e.rewards, rewards.data());
    require_finite(file, e.rewards, rewards.data());
    in.rewards = rewards.data();

    std::vector<uint8_t> terminations(steps), truncations(steps);
    file.read_flags(e.terminations, terminations.data());
    file.read_flags(e.truncations, truncations.data());
    for (uint64_t s = 0; s + 1 < steps; ++s) {
        if (terminations[s] || truncations[s]) {
            fail(ErrorKind::format, file.where(), e.group, " ends at step ", s, " (",
                 terminations[s] ? e.terminations.name : e.truncations.name, "[", s, "] is set) but has ", steps,
                 " steps; an episode may end only at its last step, ", steps - 1);
        }
    }
    // Terminated when the last step says so (also when both flags are set:
    // reaching a terminal state outranks the time limit); otherwise the
    // episode was cut off, whether or not its truncation flag is set.
    in.terminated = terminations[steps - 1] != 0;
    in.demonstrator = 0;
    with_file_context(file, e.group + ": ", [&] { ds->add_episode(in, ErrorKind::format); });
}

}  // namespace

bool hdf5_has_minari_layout(const std::string& path) {
    const Hdf5File file(path);
    for (const std::string& name : file.root_names()) {
        if (is_episode_name(name) && file.kind_of(name) == Hdf5NodeKind::group) return true;
    }
    return false;
}

Dataset load_minari(const std::string& path, const LoadOptions& options) {
    const MinariSource source = resolve_source(path);
    // The HDF5 file first: a missing file is reported as such, not as an
    // unreadable metadata.json beside it.
    const Hdf5File file(source.hdf5_path);
    const MinariMetadata metadata = read_minari_metadata(source.metadata_path);
    const std::vector<EpisodeGroup> groups = episode_groups(file);
    if (groups.empty()) {
        fail(ErrorKind::format, file.where(),
             "no root group is named episode_<i>; this is not a Minari main_data.hdf5");
    }

    // Describe every episode before reading any of them, so that the memory
    // plan is checked before the first large allocation.
    std::vector<EpisodeLayout> episodes;
    episodes.reserve(groups.size());
    uint64_t transitions = 0;
    for (const EpisodeGroup& g : groups) {
        episodes.push_back(describe_episode(file, g));
        const EpisodeLayout& e = episodes.back();
        const EpisodeLayout& first = episodes.front();
        for (const auto& [info, reference] :
             {std::pair{&e.observations, &first.observations}, std::pair{&e.actions, &first.actions}}) {
            if (!same_trailing_dims(*info, *reference)) {
                fail(ErrorKind::format, file.where(), info->name, " has shape ", describe_shape(info->dims), " but ",
                     reference->name, " has ", describe_shape(reference->dims),
                     "; every episode must have rows of the same shape");
            }
            if (info->is_integral() != reference->is_integral()) {
                fail(ErrorKind::format, file.where(), info->name, " has dtype ", info->dtype, " but ", reference->name,
                     " has ", reference->dtype, "; every episode must store the same kind of values");
            }
        }
        if (!checked_add(transitions, e.steps, &transitions)) {
            fail(ErrorKind::format, file.where(), "the episodes' step counts overflow");
        }
    }
    ActionPlan plan = plan_shape(file, metadata, episodes.front());
    if (plan.count_from_data) plan.shape.action_count = 1;  // the count does not change the byte size
    check_memory_plan(options, plan.shape, transitions, file.path().c_str());
    if (plan.count_from_data) plan.shape.action_count = count_actions(file, episodes);

    Dataset ds(plan.shape);
    ds.reserve_more(static_cast<size_t>(transitions), false);
    for (const EpisodeLayout& e : episodes) add_episode(file, e, plan, &ds);
    return ds;
}

}  // namespace pidail
