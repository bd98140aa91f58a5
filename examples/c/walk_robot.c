/*
 * walk_robot: a host-written controller that makes HalfCheetahODE-v0 run,
 * through the public C API only.
 *
 *   walk_robot [SEED [FRAME_PREFIX]]
 *
 * The controller is an open-loop gait, tuned by hand: every joint of a leg
 * (thigh, shin, foot) swings with the same sine of the step count, 0.6 of
 * the motors' range at 0.9 radians per step (2.9 Hz at the cheetah's 0.05 s
 * per step), the front leg an eighth of a cycle ahead of the back one, and the
 * amplitude ramps up over the first 20 steps so that the first strides do
 * not flip the body over. It plays one episode of the environment's default
 * 1,000 steps from reset(SEED) (default 0), and one with zero action from the
 * same seed for comparison, and prints for each the distance travelled (the
 * change of "x_position", read by name from pidail_env_info()), the return
 * and its two terms, "reward_forward" and "reward_ctrl", summed over the
 * steps. With FRAME_PREFIX it writes five frames of the gait's episode as
 * binary PPM images, FRAME_PREFIX0000.ppm ... FRAME_PREFIX1000.ppm (the step
 * number), drawn by pidail_env_render(). Exits non-zero on any error,
 * printing pidail's message.
 */
#include <math.h>
#include <pidail/pidail.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define CHECK(call)                                                          \
    do {                                                                     \
        pidail_status status_ = (call);                                      \
        if (status_ != PIDAIL_OK) {                                          \
            fprintf(stderr, "%s: %s\n", #call, pidail_last_error_message()); \
            return 1;                                                        \
        }                                                                    \
    } while (0)

#define ENV_ID "HalfCheetahODE-v0"
#define MAX_INFO 16
#define FRAME_WIDTH 600
#define FRAME_HEIGHT 400
#define FRAME_EVERY 250

static const double kPi = 3.14159265358979323846;

/* The gait's action at step t: joints 0-2 are the back thigh, shin and foot,
 * 3-5 the front ones. */
static void gait(long t, float* action) {
    const double ramp = t < 20 ? (double)(t + 1) / 20.0 : 1.0;
    int j;
    for (j = 0; j < 6; ++j) {
        const double phase = j < 3 ? 0.0 : kPi / 4.0;
        action[j] = (float)(ramp * 0.6 * sin(0.9 * (double)t + phase));
    }
}

/* What one episode gave. */
typedef struct {
    double distance; /* x_position at the end minus after the reset, metres */
    double total;    /* the return */
    double forward;  /* reward_forward summed over the steps */
    double ctrl;     /* reward_ctrl summed over the steps */
    long steps;
} outcome;

/* The index of the info value `name`, or -1. */
static int info_index(const pidail_env* env, const char* name) {
    const char* names[MAX_INFO];
    size_t count = 0;
    size_t i;
    if (pidail_env_info_names(env, names, MAX_INFO, &count) != PIDAIL_OK) return -1;
    for (i = 0; i < count; ++i) {
        if (strcmp(names[i], name) == 0) return (int)i;
    }
    return -1;
}

static int write_frame(const pidail_env* env, const char* prefix, long step, unsigned char* rgb) {
    char path[4096];
    FILE* f;
    CHECK(pidail_env_render(env, rgb, (size_t)FRAME_WIDTH * FRAME_HEIGHT * 3, FRAME_WIDTH, FRAME_HEIGHT));
    snprintf(path, sizeof path, "%s%04ld.ppm", prefix, step);
    f = fopen(path, "wb");
    if (f == NULL) {
        perror(path);
        return 1;
    }
    fprintf(f, "P6\n%d %d\n255\n", FRAME_WIDTH, FRAME_HEIGHT);
    if (fwrite(rgb, 1, (size_t)FRAME_WIDTH * FRAME_HEIGHT * 3, f) != (size_t)FRAME_WIDTH * FRAME_HEIGHT * 3) {
        perror(path);
        fclose(f);
        return 1;
    }
    if (fclose(f) != 0) {
        perror(path);
        return 1;
    }
    printf("wrote %s\n", path);
    return 0;
}

/* One episode from reset(seed), with the gait or with zero action; frames of it when prefix is not NULL. */
static int play(pidail_env* env, uint64_t seed, int use_gait, const char* prefix, outcome* out) {
    const int x_at = info_index(env, "x_position");
    const int forward_at = info_index(env, "reward_forward");
    const int ctrl_at = info_index(env, "reward_ctrl");
    float obs[64];
    float action[6] = {0};
    double info[MAX_INFO];
    size_t count = 0;
    double x0;
    unsigned char* rgb = NULL;
    pidail_step_result r;
    int failed = 0;

    if (x_at < 0 || forward_at < 0 || ctrl_at < 0) {
        fprintf(stderr, "%s reports no x_position, reward_forward or reward_ctrl\n", ENV_ID);
        return 1;
    }
    memset(out, 0, sizeof *out);
    CHECK(pidail_env_reset(env, seed, obs, sizeof obs / sizeof obs[0]));
    CHECK(pidail_env_info(env, info, MAX_INFO, &count));
    x0 = info[x_at];
    if (prefix != NULL) {
        rgb = malloc((size_t)FRAME_WIDTH * FRAME_HEIGHT * 3);
        if (rgb == NULL) {
            fprintf(stderr, "out of memory\n");
            return 1;
        }
        failed = write_frame(env, prefix, 0, rgb);
    }
    memset(&r, 0, sizeof r);
    r.struct_size = sizeof r;
    while (!failed && !r.terminated && !r.truncated) {
        if (use_gait) gait(out->steps, action);
        if (pidail_env_step(env, action, 6, obs, sizeof obs / sizeof obs[0], &r) != PIDAIL_OK ||
            pidail_env_info(env, info, MAX_INFO, &count) != PIDAIL_OK) {
            fprintf(stderr, "step %ld: %s\n", out->steps, pidail_last_error_message());
            failed = 1;
            break;
        }
        ++out->steps;
        out->total += r.reward;
        out->forward += info[forward_at];
        out->ctrl += info[ctrl_at];
        if (prefix != NULL && out->steps % FRAME_EVERY == 0) failed = write_frame(env, prefix, out->steps, rgb);
    }
    out->distance = info[x_at] - x0;
    free(rgb);
    return failed;
}

int main(int argc, char** argv) {
    const uint64_t seed = argc > 1 ? strtoull(argv[1], NULL, 10) : 0;
    const char* prefix = argc > 2 && argv[2][0] != '\0' ? argv[2] : NULL;
    pidail_env* env = NULL;
    pidail_space actions;
    outcome still, walking;

    CHECK(pidail_env_make(ENV_ID, NULL, &env));
    memset(&actions, 0, sizeof actions);
    actions.struct_size = sizeof actions;
    CHECK(pidail_env_action_space(env, &actions));
    if (actions.kind != PIDAIL_SPACE_BOX || actions.dim != 6) {
        fprintf(stderr, "%s: expected 6 continuous actions, got %d\n", ENV_ID, (int)actions.dim);
        pidail_env_free(env);
        return 1;
    }
    if (play(env, seed, 0, NULL, &still) != 0 || play(env, seed, 1, prefix, &walking) != 0) {
        pidail_env_free(env);
        return 1;
    }
    pidail_env_free(env);

    printf("%s, seed %llu, %ld steps\n", ENV_ID, (unsigned long long)seed, walking.steps);
    printf("  %-12s %12s %10s %10s %10s\n", "controller", "distance (m)", "return", "forward", "ctrl");
    printf("  %-12s %12.2f %10.1f %10.1f %10.1f\n", "zero action", still.distance, still.total, still.forward,
           still.ctrl);
    printf("  %-12s %12.2f %10.1f %10.1f %10.1f\n", "gait", walking.distance, walking.total, walking.forward,
           walking.ctrl);
    printf("the gait ran %.2f m farther than zero action\n", walking.distance - still.distance);
    return 0;
}
