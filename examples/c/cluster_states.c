/*
 * cluster_states: group the states of a dataset the way PIDAIL does before
 * pruning, with both clusterers of the C API.
 *
 *   cluster_states              cluster a built-in synthetic dataset
 *   cluster_states DATA.npz     cluster the observations of a dataset file
 *
 * It runs k-means (k-means++ seeding, several restarts, standardised
 * features), then average-linkage agglomerative clustering cut at a
 * distance threshold, then re-cuts that dendrogram at other thresholds and
 * counts without recomputing it — the cheap way to tune a threshold — and
 * labels a new state with both clusterings. Exits non-zero on any error,
 * printing pidail's message.
 */
#include <pidail/pidail.h>
#include <stdio.h>
#include <stdlib.h>

#define CHECK(call)                                                          \
    do {                                                                     \
        pidail_status status_ = (call);                                      \
        if (status_ != PIDAIL_OK) {                                          \
            fprintf(stderr, "%s: %s\n", #call, pidail_last_error_message()); \
            return 1;                                                        \
        }                                                                    \
    } while (0)

/* Three "situations" a demonstrator meets, 400 states each, 4 features, the
   last one on a 100x larger scale (so standardising matters). */
static pidail_status synthetic_dataset(pidail_dataset** out) {
    enum { EPISODES = 12, STEPS = 99, OBS = 4 };
    static const float centre[3][OBS] = {{0, 0, 0, 0}, {3, 3, 0, 100}, {-3, 2, 2, -100}};
    static float obs[(STEPS + 1) * OBS];
    static int32_t actions[STEPS];
    static float rewards[STEPS];
    unsigned seed = 12345u;
    pidail_status s = pidail_dataset_create(out, OBS, PIDAIL_ACTION_DISCRETE, 2);
    for (int e = 0; e < EPISODES && s == PIDAIL_OK; ++e) {
        for (int t = 0; t <= STEPS; ++t) {
            const float* c = centre[(e + t / 34) % 3];
            for (int j = 0; j < OBS; ++j) {
                seed = seed * 1103515245u + 12345u; /* a small portable LCG */
                const float noise = (float)((seed >> 8) & 0xffff) / 65536.0f - 0.5f;
                obs[t * OBS + j] = c[j] + noise * (j == 3 ? 50.0f : 0.5f);
            }
            if (t < STEPS) {
                actions[t] = t % 2;
                rewards[t] = 1.0f;
            }
        }
        s = pidail_dataset_add_episode(*out, STEPS, obs, actions, rewards, false, 0, NULL);
    }
    return s;
}

static void print_sizes(const char* what, const pidail_clustering* c) {
    int32_t count = pidail_clustering_count(c);
    const int32_t* labels = pidail_clustering_labels(c);
    int64_t sizes[64] = {0};
    for (int64_t i = 0; i < pidail_clustering_size(c); ++i) {
        if (labels[i] < 64) ++sizes[labels[i]];
    }
    printf("%-34s %3d clusters, sizes", what, (int)count);
    for (int32_t k = 0; k < count && k < 8; ++k) printf(" %lld", (long long)sizes[k]);
    printf("%s\n", count > 8 ? " ..." : "");
}

int main(int argc, char** argv) {
    pidail_dataset* ds = NULL;
    if (argc > 1) {
        CHECK(pidail_dataset_load(argv[1], NULL, &ds));
    } else {
        CHECK(synthetic_dataset(&ds));
    }
    pidail_matrix_view states;
    CHECK(pidail_dataset_observations(ds, &states));
    printf("%lld states of %lld features\n", (long long)states.rows, (long long)states.cols);

    /* k-means on z-scores; the same seed gives the same labels on any
       number of threads. */
    pidail_kmeans_def km;
    CHECK(PIDAIL_KMEANS_DEF_INIT(&km));
    km.k = 3;
    km.standardize = true;
    km.seed = 7;
    pidail_clustering* kmeans = NULL;
    CHECK(pidail_kmeans_fit(&states, &km, &kmeans));
    print_sizes("k-means, k = 3, standardised:", kmeans);
    printf("  inertia %.3f\n", pidail_clustering_inertia(kmeans));

    /* Agglomerative clustering needs a distance matrix of about 2 n^2 bytes
       for average linkage; larger datasets fail cleanly with PIDAIL_ENOMEM. */
    pidail_agglomerative_def ag;
    CHECK(PIDAIL_AGGLOMERATIVE_DEF_INIT(&ag));
    ag.linkage = PIDAIL_LINKAGE_AVERAGE;
    ag.standardize = true;
    ag.n_clusters = 0;
    ag.distance_threshold = 2.0;
    pidail_clustering* tree = NULL;
    CHECK(pidail_agglomerative_fit(&states, &ag, &tree));
    print_sizes("average linkage, threshold 2.0:", tree);

    /* Re-cut the same dendrogram: linear time, no new distances. */
    const double thresholds[] = {0.25, 1.0, 4.0};
    for (int i = 0; i < 3; ++i) {
        pidail_clustering* cut = NULL;
        char what[64];
        CHECK(pidail_clustering_cut(tree, thresholds[i], 0, &cut));
        snprintf(what, sizeof what, "  re-cut at threshold %.2f:", thresholds[i]);
        print_sizes(what, cut);
        pidail_clustering_free(cut);
    }
    pidail_clustering* three = NULL;
    CHECK(pidail_clustering_cut(tree, 0.0, 3, &three));
    print_sizes("  re-cut into 3 clusters:", three);

    /* Label a new state with both: nearest centre, nearest cluster mean. */
    const float state[4] = {2.9f, 3.1f, 0.1f, 95.0f};
    const pidail_matrix_view one = {state, 1, 4, 4, 1};
    int32_t by_kmeans = -1, by_tree = -1;
    CHECK(pidail_clustering_predict(kmeans, &one, &by_kmeans, 1));
    CHECK(pidail_clustering_predict(three, &one, &by_tree, 1));
    printf("a new state (2.9, 3.1, 0.1, 95): k-means cluster %d, agglomerative cluster %d\n", (int)by_kmeans,
           (int)by_tree);

    pidail_clustering_free(three);
    pidail_clustering_free(tree);
    pidail_clustering_free(kmeans);
    pidail_dataset_free(ds);
    return 0;
}
