/*
 * dlopen_host: the pattern a game-engine plugin follows. This program links
 * nothing of pidail at build time: it loads libpidail.so with dlopen at run
 * time, refuses a library whose ABI differs from the headers it was built
 * with, resolves the few functions it calls by name, and runs the prune
 * pipeline (k-means, group dispersion, select) on demonstrations it owns.
 *
 *   dlopen_host LIBRARY_PATH
 *
 * The host's data: 200 episodes on a line, the agent walking from x = 1 to
 * the goal at x = 0 in steps of 0.1; right of x = 0.5 the demonstrator is
 * indecisive and steps away half the time. It prints what pruning kept and
 * how the removed transitions match the deviated steps.
 */
#include <dlfcn.h>
#include <pidail/pidail.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The functions used, as pointer types taken from the public prototypes. */
typedef uint32_t (*abi_version_fn)(void);
typedef const char* (*last_error_fn)(void);
typedef pidail_status (*dataset_create_fn)(pidail_dataset**, int32_t, pidail_action_kind, int32_t);
typedef pidail_status (*dataset_add_episode_fn)(pidail_dataset*, int64_t, const float*, const void*, const float*, bool,
                                                int32_t, const uint8_t*);
typedef void (*dataset_free_fn)(pidail_dataset*);
typedef pidail_status (*kmeans_def_init_fn)(pidail_kmeans_def*, size_t);
typedef pidail_status (*prune_def_init_fn)(pidail_prune_def*, size_t);
typedef pidail_status (*prune_with_kmeans_fn)(const pidail_dataset*, const pidail_kmeans_def*, const pidail_prune_def*,
                                              pidail_dataset**, pidail_prune_report**);
typedef int64_t (*report_kept_fn)(const pidail_prune_report*);
typedef int64_t (*report_size_fn)(const pidail_prune_report*);
typedef pidail_status (*report_quality_fn)(const pidail_prune_report*, const pidail_dataset*, pidail_prune_quality*);
typedef void (*report_free_fn)(pidail_prune_report*);

typedef struct {
    last_error_fn last_error;
    dataset_create_fn dataset_create;
    dataset_add_episode_fn dataset_add_episode;
    dataset_free_fn dataset_free;
    kmeans_def_init_fn kmeans_def_init;
    prune_def_init_fn prune_def_init;
    prune_with_kmeans_fn prune_with_kmeans;
    report_kept_fn report_kept;
    report_size_fn report_size;
    report_quality_fn report_quality;
    report_free_fn report_free;
} api;

/* dlsym returns an object pointer; ISO C has no conversion to a function
   pointer, so the address is copied into the function pointer's bytes (the
   way POSIX describes). */
static void resolve(void* lib, const char* name, void* function_pointer, size_t size, int* missing) {
    void* f = dlsym(lib, name);
    if (f == NULL) {
        fprintf(stderr, "dlopen_host: the library has no %s\n", name);
        *missing = 1;
    }
    memcpy(function_pointer, &f, size);
}

#define RESOLVE(lib, name, fp, missing) resolve((lib), (name), &(fp), sizeof(fp), (missing))

/* A small deterministic generator, so the host's data is the same everywhere. */
static uint64_t next(uint64_t* s) {
    uint64_t z = (*s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

static int record(const api* p, pidail_dataset* ds) {
    uint64_t rng = 7;
    int e;
    for (e = 0; e < 200; ++e) {
        float obs[101];
        int32_t actions[100];
        float rewards[100];
        uint8_t deviated[100];
        int x = 10; /* tenths */
        int t = 0;
        obs[0] = 1.0f;
        while (x > 0 && t < 100) {
            const int unsure = x > 5 && (next(&rng) >> 11) % 2 == 0;
            actions[t] = unsure ? 1 : 0; /* 0: toward the goal, 1: away */
            deviated[t] = (uint8_t)unsure;
            x += actions[t] == 0 ? -1 : 1;
            if (x > 10) x = 10;
            rewards[t] = x == 0 ? 1.0f : 0.0f;
            obs[++t] = (float)x / 10.0f;
        }
        if (p->dataset_add_episode(ds, t, obs, actions, rewards, x == 0, 0, deviated) != PIDAIL_OK) return 1;
    }
    return 0;
}

int main(int argc, char** argv) {
    void* lib;
    api p;
    int missing = 0;
    abi_version_fn abi = NULL;
    pidail_dataset* ds = NULL;
    pidail_dataset* kept = NULL;
    pidail_prune_report* report = NULL;
    pidail_kmeans_def km;
    pidail_prune_def pd;
    pidail_prune_quality q;
    if (argc != 2) {
        fprintf(stderr, "usage: dlopen_host LIBRARY_PATH\n");
        return 2;
    }
    lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (lib == NULL) {
        fprintf(stderr, "dlopen_host: %s\n", dlerror());
        return 1;
    }
    RESOLVE(lib, "pidail_abi_version", abi, &missing);
    if (abi == NULL) return 1;
    if (abi() != PIDAIL_ABI_VERSION) {
        fprintf(stderr, "dlopen_host: the library's ABI is %u but this host was built for %u\n", abi(),
                (unsigned)PIDAIL_ABI_VERSION);
        return 1;
    }
    RESOLVE(lib, "pidail_last_error_message", p.last_error, &missing);
    RESOLVE(lib, "pidail_dataset_create", p.dataset_create, &missing);
    RESOLVE(lib, "pidail_dataset_add_episode", p.dataset_add_episode, &missing);
    RESOLVE(lib, "pidail_dataset_free", p.dataset_free, &missing);
    RESOLVE(lib, "pidail_kmeans_def_init", p.kmeans_def_init, &missing);
    RESOLVE(lib, "pidail_prune_def_init", p.prune_def_init, &missing);
    RESOLVE(lib, "pidail_prune_with_kmeans", p.prune_with_kmeans, &missing);
    RESOLVE(lib, "pidail_prune_report_kept", p.report_kept, &missing);
    RESOLVE(lib, "pidail_prune_report_size", p.report_size, &missing);
    RESOLVE(lib, "pidail_prune_report_quality", p.report_quality, &missing);
    RESOLVE(lib, "pidail_prune_report_free", p.report_free, &missing);
    if (missing) return 1;
    printf("loaded %s, ABI %u\n", argv[1], abi());

    if (p.dataset_create(&ds, 1, PIDAIL_ACTION_DISCRETE, 2) != PIDAIL_OK || record(&p, ds) != 0 ||
        p.kmeans_def_init(&km, sizeof km) != PIDAIL_OK || p.prune_def_init(&pd, sizeof pd) != PIDAIL_OK) {
        fprintf(stderr, "dlopen_host: %s\n", p.last_error());
        return 1;
    }
    km.k = 11; /* one group per position */
    km.seed = 1;
    pd.method = PIDAIL_PRUNE_GROUP_DISPERSION;
    pd.remove_above_percentile = 50.0;
    if (p.prune_with_kmeans(ds, &km, &pd, &kept, &report) != PIDAIL_OK) {
        fprintf(stderr, "dlopen_host: %s\n", p.last_error());
        return 1;
    }
    q.struct_size = sizeof q;
    if (p.report_quality(report, ds, &q) != PIDAIL_OK) {
        fprintf(stderr, "dlopen_host: %s\n", p.last_error());
        return 1;
    }
    /* Group dispersion removes whole groups: those right of 0.5, where half
       the steps deviate, so precision is about a half and recall near 1. */
    printf(
        "pruned with k-means and group dispersion: kept %lld of %lld transitions; of the deviated steps, "
        "recall %.2f, precision %.2f\n",
        (long long)p.report_kept(report), (long long)p.report_size(report), q.recall, q.precision);
    p.report_free(report);
    p.dataset_free(kept);
    p.dataset_free(ds);
#if defined(__SANITIZE_ADDRESS__)
    /* Under AddressSanitizer the library stays loaded: LeakSanitizer cannot
       follow pointers held by an unloaded library's data and would report
       its runtime's allocations as leaks. */
    (void)lib;
#else
    dlclose(lib); /* what a plugin does when the engine unloads it */
#endif
    return 0;
}
