/* The experiment from C: a configuration checked (bad fields named by their
 * path), a small run writing its results folder, and a progress callback
 * that stops it, after which the finished runs are still written. Public
 * headers only. */
#define _POSIX_C_SOURCE 200809L

#define PIDAIL_EXPERIMENTAL /* the experiment runner is the experimental tier */
#include <pidail/pidail.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"

static const char* kConfig =
    "{\"demonstrators\": [{\"episodes\": 3, \"noise\": {\"kind\": \"epsilon\", \"epsilon\": 0.3}}],"
    " \"clusterers\": [{\"kind\": \"kmeans\", \"k\": 10}],"
    " \"pruners\": [{\"method\": \"group_dispersion\"}, {\"method\": \"action_value\", \"keep_percent\": 50}],"
    " \"learner\": {\"kind\": \"bc\", \"epochs\": 1}, \"seeds\": 2,"
    " \"evaluation\": {\"episodes\": 1, \"final_episodes\": 2}}";

static int count_lines(const char* path) {
    FILE* f = fopen(path, "r");
    int lines = 0;
    int c;
    if (f == NULL) return -1;
    while ((c = fgetc(f)) != EOF) lines += c == '\n';
    fclose(f);
    return lines;
}

typedef struct {
    int64_t last_done;
    int stop_after;
} watch;

static int32_t on_progress(const pidail_progress* p, void* user_data) {
    watch* w = (watch*)user_data;
    if (strcmp(p->stage, "experiment") != 0 || p->total != 6) return 1;
    w->last_done = p->done;
    return w->stop_after > 0 && p->done >= w->stop_after ? 1 : 0;
}

static void test_experiment(void) {
    char dir[] = "/tmp/pidail-experiment-XXXXXX";
    char path[256];
    watch w;
    REQUIRE(mkdtemp(dir) != NULL);

    CHECK_STATUS(pidail_experiment_check("{\"pruners\": [{\"horizon\": 0}]}", "bad.json"), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("config.pruners[0].horizon is 0");
    CHECK_STATUS(pidail_experiment_check("{\"learner\": {\"kind\": \"ppo\"}}", NULL), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("config.learner.kind is \"ppo\"");
    /* Hostile texts: a number past double's range, nesting 100,000 deep. */
    CHECK_STATUS(pidail_experiment_check("{\"seeds\": 1e999}", "bad.json"), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("config.seeds holds a number out of range");
    {
        enum { kDepth = 100000 };
        char* deep = malloc(2 * kDepth + 16);
        REQUIRE(deep != NULL);
        strcpy(deep, "{\"seeds\": ");
        memset(deep + 10, '[', kDepth);
        memset(deep + 10 + kDepth, ']', kDepth);
        strcpy(deep + 10 + 2 * kDepth, "}");
        CHECK_STATUS(pidail_experiment_check(deep, "deep.json"), PIDAIL_EINVAL);
        CHECK_MESSAGE_HAS("more than 32 levels deep");
        free(deep);
    }
    CHECK_STATUS(pidail_experiment_check(kConfig, "small.json"), PIDAIL_OK);
    CHECK_STATUS(pidail_experiment_run(kConfig, NULL, NULL, NULL, NULL), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("output_dir");

    w.last_done = -1;
    w.stop_after = 0;
    REQUIRE_STATUS(pidail_experiment_run(kConfig, "small.json", dir, on_progress, &w), PIDAIL_OK);
    CHECK(w.last_done == 6); /* 2 seeds x (the baseline + 2 pruners) */
    snprintf(path, sizeof path, "%s/runs.csv", dir);
    CHECK(count_lines(path) == 7);
    snprintf(path, sizeof path, "%s/summary.md", dir);
    CHECK(count_lines(path) > 5);

    w.stop_after = 2;
    CHECK_STATUS(pidail_experiment_run(kConfig, "small.json", dir, on_progress, &w), PIDAIL_ECANCELLED);
    CHECK_MESSAGE_HAS("after 2 of 6 runs");
    snprintf(path, sizeof path, "%s/runs.csv", dir);
    CHECK(count_lines(path) == 3); /* replaced by the stopped run's two */
    {
        const char* files[] = {"config.json", "runs.csv", "curves.csv", "results.json", "summary.md"};
        size_t i;
        for (i = 0; i < sizeof files / sizeof files[0]; ++i) {
            snprintf(path, sizeof path, "%s/%s", dir, files[i]);
            remove(path);
        }
    }
    remove(dir);
}

int main(void) {
    RUN(test_experiment);
    return check_summary();
}
