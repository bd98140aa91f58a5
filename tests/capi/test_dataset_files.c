/* Dataset files: pidail_dataset_save / _load round trips (default and explicit defs), error
 * statuses for bad paths and contents, atomic replacement, and the
 * pidail_dataset_load_def options struct. */
#define _POSIX_C_SOURCE 200809L

#include <dirent.h>
#include <errno.h>
#include <pidail/pidail.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include "check.h"
#include "fixtures.h"

/* ---- files and directories ------------------------------------------------ */

static char g_root[64]; /* this run's scratch directory */

static const char* path_in(char* buffer, size_t size, const char* dir, const char* name) {
    REQUIRE(snprintf(buffer, size, "%s/%s", dir, name) < (int)size);
    return buffer;
}

static void write_bytes(const char* path, const void* data, size_t size) {
    FILE* f = fopen(path, "wb");
    REQUIRE(f != NULL);
    REQUIRE(fwrite(data, 1, size, f) == size);
    REQUIRE(fclose(f) == 0);
}

/* The whole file, malloc'd; *size receives its length. */
static unsigned char* read_bytes(const char* path, size_t* size) {
    FILE* f = fopen(path, "rb");
    unsigned char* data;
    long n;
    REQUIRE(f != NULL);
    REQUIRE(fseek(f, 0, SEEK_END) == 0);
    n = ftell(f);
    REQUIRE(n >= 0);
    REQUIRE(fseek(f, 0, SEEK_SET) == 0);
    data = (unsigned char*)malloc((size_t)n + 1);
    REQUIRE(data != NULL);
    REQUIRE(fread(data, 1, (size_t)n, f) == (size_t)n);
    fclose(f);
    *size = (size_t)n;
    return data;
}

static int exists(const char* path) {
    struct stat st;
    return stat(path, &st) == 0;
}

static int is_directory(const char* path) {
    struct stat st;
    return stat(path, &st) == 0 && S_ISDIR(st.st_mode);
}

/* Number of entries in `dir` (without . and ..); *stray counts names that
 * look like temporary files (anything other than the names in `expected`). */
static int list_directory(const char* dir, const char* const* expected, int n_expected, int* stray) {
    DIR* d = opendir(dir);
    struct dirent* e;
    int count = 0;
    *stray = 0;
    REQUIRE(d != NULL);
    while ((e = readdir(d)) != NULL) {
        int i, known = 0;
        if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0) continue;
        ++count;
        for (i = 0; i < n_expected; ++i) known |= strcmp(e->d_name, expected[i]) == 0;
        if (!known) {
            ++*stray;
            fprintf(stderr, "    unexpected entry in %s: %s\n", dir, e->d_name);
        }
    }
    closedir(d);
    return count;
}

static void remove_tree(const char* path) {
    struct stat st;
    if (lstat(path, &st) != 0) return;
    if (S_ISDIR(st.st_mode)) {
        DIR* d = opendir(path);
        struct dirent* e;
        if (d != NULL) {
            while ((e = readdir(d)) != NULL) {
                char child[4096];
                if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0) continue;
                if (snprintf(child, sizeof child, "%s/%s", path, e->d_name) < (int)sizeof child) remove_tree(child);
            }
            closedir(d);
        }
        rmdir(path);
    } else {
        unlink(path);
    }
}

/* A fresh, empty directory under the run's root. */
static const char* fresh_dir(char* buffer, size_t size, const char* name) {
    path_in(buffer, size, g_root, name);
    remove_tree(buffer);
    REQUIRE(mkdir(buffer, 0755) == 0);
    return buffer;
}

/* ---- round trips ---------------------------------------------------------- */

static pidail_dataset* load_ok(const char* path) {
    pidail_dataset* out = SENTINEL_DATASET;
    REQUIRE_STATUS(pidail_dataset_load(path, NULL, &out), PIDAIL_OK);
    REQUIRE(out != SENTINEL_DATASET && out != NULL);
    return out;
}

static void round_trip(pidail_dataset* ds, const char* name) {
    char dir[256], path[512], other[512];
    pidail_dataset_load_def def;
    pidail_dataset* loaded;
    snapshot s;
    unsigned char *a, *b;
    size_t na, nb;
    fresh_dir(dir, sizeof dir, name);
    path_in(path, sizeof path, dir, "data.npz");
    snapshot_take(ds, &s);
    REQUIRE_STATUS(pidail_dataset_save(ds, path), PIDAIL_OK);
    CHECK(dataset_unchanged(ds, &s)); /* saving only reads */

    loaded = load_ok(path);
    CHECK(datasets_equal(ds, loaded));
    pidail_dataset_free(loaded);

    loaded = SENTINEL_DATASET;
    CHECK_STATUS(pidail_dataset_load(path, NULL, &loaded), PIDAIL_OK);
    if (loaded != SENTINEL_DATASET) {
        CHECK(datasets_equal(ds, loaded));
        pidail_dataset_free(loaded);
    }

    REQUIRE_STATUS(PIDAIL_DATASET_LOAD_DEF_INIT(&def), PIDAIL_OK);
    def.format = PIDAIL_FORMAT_NPZ;
    loaded = SENTINEL_DATASET;
    CHECK_STATUS(pidail_dataset_load(path, &def, &loaded), PIDAIL_OK);
    if (loaded != SENTINEL_DATASET) {
        CHECK(datasets_equal(ds, loaded));
        pidail_dataset_free(loaded);
    }

    /* The same dataset always gives the same bytes. */
    path_in(other, sizeof other, dir, "again.npz");
    REQUIRE_STATUS(pidail_dataset_save(ds, other), PIDAIL_OK);
    a = read_bytes(path, &na);
    b = read_bytes(other, &nb);
    CHECK(na == nb && na > 0 && memcmp(a, b, na) == 0);
    /* It is a ZIP archive (numpy.load reads it). */
    CHECK(na >= 4 && a[0] == 'P' && a[1] == 'K');
    free(a);
    free(b);
    snapshot_free(&s);
}

static void test_round_trip_discrete(void) {
    static const int64_t lengths[] = {3, 1, 5};
    pidail_dataset* ds = dataset_make(4, PIDAIL_ACTION_DISCRETE, 3, lengths, 3, false, 1);
    round_trip(ds, "discrete");
    pidail_dataset_free(ds);
    ds = dataset_make(4, PIDAIL_ACTION_DISCRETE, 3, lengths, 3, true, 2);
    CHECK(view_of(ds).deviated != NULL);
    round_trip(ds, "discrete_deviated");
    pidail_dataset_free(ds);
}

static void test_round_trip_continuous(void) {
    static const int64_t lengths[] = {2, 4};
    pidail_dataset* ds = dataset_make(3, PIDAIL_ACTION_CONTINUOUS, 2, lengths, 2, false, 3);
    round_trip(ds, "continuous");
    pidail_dataset_free(ds);
    ds = dataset_make(3, PIDAIL_ACTION_CONTINUOUS, 2, lengths, 2, true, 4);
    round_trip(ds, "continuous_deviated");
    pidail_dataset_free(ds);
}

static void test_round_trip_empty(void) {
    pidail_dataset* ds = NULL;
    pidail_dataset* loaded;
    pidail_dataset_view v;
    char path[512];
    REQUIRE_STATUS(pidail_dataset_create(&ds, 5, PIDAIL_ACTION_DISCRETE, 7), PIDAIL_OK);
    round_trip(ds, "empty_discrete");
    loaded = load_ok(path_in(path, sizeof path, g_root, "empty_discrete/data.npz"));
    v = view_of(loaded);
    CHECK(v.size == 0 && v.episode_count == 0);
    CHECK(v.obs_dim == 5 && v.kind == PIDAIL_ACTION_DISCRETE && v.action_count == 7 && v.action_dim == 1);
    pidail_dataset_free(loaded);
    pidail_dataset_free(ds);

    REQUIRE_STATUS(pidail_dataset_create(&ds, 2, PIDAIL_ACTION_CONTINUOUS, 6), PIDAIL_OK);
    round_trip(ds, "empty_continuous");
    loaded = load_ok(path_in(path, sizeof path, g_root, "empty_continuous/data.npz"));
    v = view_of(loaded);
    CHECK(v.size == 0);
    CHECK(v.obs_dim == 2 && v.kind == PIDAIL_ACTION_CONTINUOUS && v.action_dim == 6 && v.action_count == 0);
    pidail_dataset_free(loaded);
    pidail_dataset_free(ds);
}

static void test_round_trip_keeps_gaps(void) {
    static const int64_t lengths[] = {4, 2, 3};
    static const uint8_t keep[9] = {0, 1, 0, 1, 0, 0, 1, 1, 1};
    pidail_dataset* ds = dataset_make(2, PIDAIL_ACTION_DISCRETE, 3, lengths, 3, true, 6);
    pidail_dataset* sel = NULL;
    pidail_dataset* loaded;
    pidail_dataset_view v;
    char path[512];
    episode e;
    REQUIRE_STATUS(pidail_dataset_select(ds, keep, 9, &sel), PIDAIL_OK);
    round_trip(sel, "gaps");
    loaded = load_ok(path_in(path, sizeof path, g_root, "gaps/data.npz"));
    v = view_of(loaded);
    CHECK(v.size == 5 && v.episode_count == 2);
    CHECK(v.episode[0] == 0 && v.episode[1] == 0 && v.episode[2] == 2);
    CHECK(v.step[0] == 1 && v.step[1] == 3 && v.step[2] == 0);
    CHECK(v.demonstrator[4] == 2);
    /* A loaded dataset grows like any other: the next id is the largest + 1. */
    episode_make(&e, 1, 2, PIDAIL_ACTION_DISCRETE, 3, 0);
    CHECK_STATUS(episode_add(loaded, &e, false, 0, true), PIDAIL_OK);
    CHECK(view_of(loaded).episode[5] == 3);
    CHECK_STATUS(episode_add(loaded, &e, false, 0, false), PIDAIL_EINVAL); /* flags were loaded too */
    episode_free(&e);
    pidail_dataset_free(loaded);
    pidail_dataset_free(sel);
    pidail_dataset_free(ds);
}

static void test_relative_path(void) {
    static const int64_t lengths[] = {2};
    pidail_dataset* ds = dataset_make(1, PIDAIL_ACTION_DISCRETE, 2, lengths, 1, false, 1);
    pidail_dataset* loaded;
    char cwd[4096], dir[256];
    int stray = 0;
    static const char* const names[] = {"relative.npz"};
    REQUIRE(getcwd(cwd, sizeof cwd) != NULL);
    fresh_dir(dir, sizeof dir, "relative");
    REQUIRE(chdir(dir) == 0);
    CHECK_STATUS(pidail_dataset_save(ds, "relative.npz"), PIDAIL_OK);
    loaded = load_ok("relative.npz");
    CHECK(datasets_equal(ds, loaded));
    pidail_dataset_free(loaded);
    REQUIRE(chdir(cwd) == 0);
    CHECK(list_directory(dir, names, 1, &stray) == 1 && stray == 0);
    pidail_dataset_free(ds);
}

/* ---- failed loads --------------------------------------------------------- */

/* A load that must fail with `want`, with the default def and with an
 * explicit one, leaving *out alone and naming the path in its message. */
static void expect_load_fails(const char* path, pidail_status want) {
    pidail_dataset* out = SENTINEL_DATASET;
    pidail_dataset_load_def def;
    pidail_clear_error();
    CHECK_STATUS(pidail_dataset_load(path, NULL, &out), want);
    CHECK(out == SENTINEL_DATASET);
    CHECK_MESSAGE_HAS("pidail_dataset_load");
    CHECK_MESSAGE_HAS(path);
    pidail_clear_error();
    CHECK(PIDAIL_DATASET_LOAD_DEF_INIT(&def) == PIDAIL_OK);
    CHECK_STATUS(pidail_dataset_load(path, &def, &out), want);
    CHECK(out == SENTINEL_DATASET);
    CHECK_MESSAGE_HAS(path);
}

static void test_load_missing_file(void) {
    char dir[256], path[512];
    fresh_dir(dir, sizeof dir, "missing");
    expect_load_fails(path_in(path, sizeof path, dir, "nothing.npz"), PIDAIL_ENOTFOUND);
    expect_load_fails(path_in(path, sizeof path, dir, "no_dir/nothing.npz"), PIDAIL_ENOTFOUND);
    write_bytes(path_in(path, sizeof path, dir, "plain"), "x", 1);
    /* A path through a regular file (ENOTDIR) does not exist either. */
    expect_load_fails(path_in(path, sizeof path, dir, "plain/nothing.npz"), PIDAIL_ENOTFOUND);
    CHECK(!exists(path));
}

static void test_load_directory_without_minari_data(void) {
    char dir[256], path[512];
    /* A folder is read as a Minari dataset; one holding neither
       data/main_data.hdf5 nor main_data.hdf5 lacks the file it names. */
    fresh_dir(dir, sizeof dir, "not_minari");
    write_bytes(path_in(path, sizeof path, dir, "readme.txt"), "not a dataset\n", 14);
    expect_load_fails(dir, PIDAIL_ENOTFOUND);
    CHECK_MESSAGE_HAS("main_data.hdf5");
    CHECK(is_directory(dir) && exists(path));
    /* An empty folder too, and one whose data/ subfolder is empty. */
    fresh_dir(dir, sizeof dir, "empty_folder");
    expect_load_fails(dir, PIDAIL_ENOTFOUND);
    REQUIRE(mkdir(path_in(path, sizeof path, dir, "data"), 0755) == 0);
    expect_load_fails(dir, PIDAIL_ENOTFOUND);
    CHECK(is_directory(path));
}

static void test_load_malformed_files(void) {
    static const int64_t lengths[] = {6, 6};
    static const unsigned char fake_zip[] = {'P', 'K', 3, 4, 0, 0, 0, 0, 'j', 'u', 'n', 'k'};
    char dir[256], path[512], good[512];
    pidail_dataset* ds = dataset_make(3, PIDAIL_ACTION_DISCRETE, 2, lengths, 2, false, 1);
    pidail_dataset_load_def def;
    pidail_dataset* out = SENTINEL_DATASET;
    unsigned char* bytes;
    size_t n;
    fresh_dir(dir, sizeof dir, "malformed");

    expect_load_fails(path_in(path, sizeof path, dir, "text.npz"), PIDAIL_ENOTFOUND);
    write_bytes(path, "this is a text file, not a dataset\n", 35);
    expect_load_fails(path, PIDAIL_EFORMAT);
    /* Forcing the .npz reader on a non-zip is a format error as well. */
    REQUIRE_STATUS(PIDAIL_DATASET_LOAD_DEF_INIT(&def), PIDAIL_OK);
    def.format = PIDAIL_FORMAT_NPZ;
    CHECK_STATUS(pidail_dataset_load(path, &def, &out), PIDAIL_EFORMAT);
    CHECK_MESSAGE_HAS(path);
    CHECK(out == SENTINEL_DATASET);

    write_bytes(path_in(path, sizeof path, dir, "empty.npz"), "", 0);
    expect_load_fails(path, PIDAIL_EFORMAT);
    CHECK_STATUS(pidail_dataset_load(path, &def, &out), PIDAIL_EFORMAT);
    CHECK(out == SENTINEL_DATASET);

    write_bytes(path_in(path, sizeof path, dir, "fake.npz"), fake_zip, sizeof fake_zip);
    expect_load_fails(path, PIDAIL_EFORMAT);

    /* A valid archive cut in half. */
    REQUIRE_STATUS(pidail_dataset_save(ds, path_in(good, sizeof good, dir, "good.npz")), PIDAIL_OK);
    bytes = read_bytes(good, &n);
    REQUIRE(n > 100);
    write_bytes(path_in(path, sizeof path, dir, "half.npz"), bytes, n / 2);
    expect_load_fails(path, PIDAIL_EFORMAT);
    CHECK_STATUS(pidail_dataset_load(path, &def, &out), PIDAIL_EFORMAT);
    CHECK(out == SENTINEL_DATASET);
    free(bytes);
    pidail_dataset_free(ds);
}

static pidail_status load_as(const char* path, int format, pidail_dataset** out) {
    pidail_dataset_load_def def;
    REQUIRE_STATUS(PIDAIL_DATASET_LOAD_DEF_INIT(&def), PIDAIL_OK);
    def.format = (pidail_file_format)format;
    pidail_clear_error();
    return pidail_dataset_load(path, &def, out);
}

/* Forcing a format changes which reader runs, not what the statuses mean:
 * a missing file is ENOTFOUND for every reader, and contents of another
 * kind are EFORMAT. */
static void test_forced_formats(void) {
    static const int64_t lengths[] = {2};
    static const int formats[] = {PIDAIL_FORMAT_AUTO, PIDAIL_FORMAT_NPZ, PIDAIL_FORMAT_MINARI, PIDAIL_FORMAT_D4RL};
    pidail_dataset* ds = dataset_make(2, PIDAIL_ACTION_DISCRETE, 2, lengths, 1, false, 1);
    pidail_dataset* out = SENTINEL_DATASET;
    char dir[256], npz[512], text[512], missing[512], through_file[512];
    size_t i;
    fresh_dir(dir, sizeof dir, "forced");
    REQUIRE_STATUS(pidail_dataset_save(ds, path_in(npz, sizeof npz, dir, "data.npz")), PIDAIL_OK);
    write_bytes(path_in(text, sizeof text, dir, "text.txt"), "hello\n", 6);
    path_in(missing, sizeof missing, dir, "missing.npz");
    path_in(through_file, sizeof through_file, text, "data.npz"); /* ENOTDIR */
    for (i = 0; i < sizeof formats / sizeof formats[0]; ++i) {
        if (!CHECK_STATUS(load_as(missing, formats[i], &out), PIDAIL_ENOTFOUND))
            fprintf(stderr, "    (format %d)\n", formats[i]);
        CHECK_MESSAGE_HAS(missing);
        CHECK(out == SENTINEL_DATASET);
        if (!CHECK_STATUS(load_as(through_file, formats[i], &out), PIDAIL_ENOTFOUND))
            fprintf(stderr, "    (format %d)\n", formats[i]);
        CHECK_MESSAGE_HAS(through_file);
        CHECK(out == SENTINEL_DATASET);
        if (!CHECK_STATUS(load_as(text, formats[i], &out), PIDAIL_EFORMAT))
            fprintf(stderr, "    (format %d)\n", formats[i]);
        CHECK_MESSAGE_HAS(text);
        CHECK(out == SENTINEL_DATASET);
    }
    /* An .npz is not HDF5; a folder is not a zip archive nor a D4RL file. */
    CHECK_STATUS(load_as(npz, PIDAIL_FORMAT_MINARI, &out), PIDAIL_EFORMAT);
    CHECK_STATUS(load_as(npz, PIDAIL_FORMAT_D4RL, &out), PIDAIL_EFORMAT);
    CHECK_STATUS(load_as(dir, PIDAIL_FORMAT_NPZ, &out), PIDAIL_EFORMAT);
    CHECK_STATUS(load_as(dir, PIDAIL_FORMAT_D4RL, &out), PIDAIL_EFORMAT);
    CHECK(out == SENTINEL_DATASET);
    pidail_dataset_free(ds);
}

static void test_null_and_empty_paths(void) {
    static const int64_t lengths[] = {1};
    pidail_dataset* ds = dataset_make(1, PIDAIL_ACTION_DISCRETE, 2, lengths, 1, false, 1);
    pidail_dataset* out = SENTINEL_DATASET;
    char path[512];
    pidail_dataset_load_def def;
    REQUIRE_STATUS(PIDAIL_DATASET_LOAD_DEF_INIT(&def), PIDAIL_OK);
    path_in(path, sizeof path, g_root, "discrete/data.npz"); /* written by the round trip */
    REQUIRE(exists(path));

    CHECK_STATUS(pidail_dataset_load(NULL, NULL, &out), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("path is NULL");
    CHECK_STATUS(pidail_dataset_load("", NULL, &out), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("path is an empty string");
    CHECK(out == SENTINEL_DATASET);
    CHECK_STATUS(pidail_dataset_load(path, NULL, NULL), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("out is NULL");

    CHECK_STATUS(pidail_dataset_load(NULL, &def, &out), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("path is NULL");
    CHECK_STATUS(pidail_dataset_load("", NULL, &out), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("path");
    CHECK(out == SENTINEL_DATASET);
    CHECK_STATUS(pidail_dataset_load(path, &def, NULL), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("out is NULL");

    CHECK_STATUS(pidail_dataset_save(NULL, path), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("ds is NULL");
    CHECK_STATUS(pidail_dataset_save(ds, NULL), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("path is NULL");
    CHECK_STATUS(pidail_dataset_save(ds, ""), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("path is an empty string");
    pidail_dataset_free(ds);
}

/* ---- saving --------------------------------------------------------------- */

static void test_save_into_missing_directory(void) {
    static const int64_t lengths[] = {2};
    pidail_dataset* ds = dataset_make(2, PIDAIL_ACTION_DISCRETE, 2, lengths, 1, false, 1);
    char dir[256], missing[512], path[768];
    int stray = 0;
    fresh_dir(dir, sizeof dir, "save_missing");
    path_in(missing, sizeof missing, dir, "no_such_dir");
    path_in(path, sizeof path, missing, "data.npz");
    pidail_clear_error();
    CHECK_STATUS(pidail_dataset_save(ds, path), PIDAIL_EIO);
    CHECK_MESSAGE_HAS("pidail_dataset_save");
    CHECK_MESSAGE_HAS(path);
    CHECK(!exists(path));
    CHECK(!exists(missing));
    CHECK(list_directory(dir, NULL, 0, &stray) == 0);
    pidail_dataset_free(ds);
}

static void test_save_onto_a_directory(void) {
    static const int64_t lengths[] = {2};
    static const char* const names[] = {"target.npz"};
    static const char* const inner[] = {"keep.txt"};
    pidail_dataset* ds = dataset_make(2, PIDAIL_ACTION_DISCRETE, 2, lengths, 1, false, 1);
    char dir[256], target[512], keep[768];
    unsigned char* bytes;
    size_t n;
    int stray = 0;
    fresh_dir(dir, sizeof dir, "save_onto_dir");
    path_in(target, sizeof target, dir, "target.npz");
    REQUIRE(mkdir(target, 0755) == 0);
    write_bytes(path_in(keep, sizeof keep, target, "keep.txt"), "precious", 8);
    pidail_clear_error();
    CHECK_STATUS(pidail_dataset_save(ds, target), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS(target);
    CHECK_MESSAGE_HAS("directory");
    CHECK(is_directory(target));
    bytes = read_bytes(keep, &n);
    CHECK(n == 8 && memcmp(bytes, "precious", 8) == 0);
    free(bytes);
    CHECK(list_directory(target, inner, 1, &stray) == 1 && stray == 0);
    CHECK(list_directory(dir, names, 1, &stray) == 1 && stray == 0); /* no temporary file left */
    pidail_dataset_free(ds);
}

static void test_save_replaces_existing_file(void) {
    static const int64_t la[] = {5, 5, 5};
    static const int64_t lb[] = {1};
    static const char* const names[] = {"data.npz"};
    pidail_dataset* a = dataset_make(3, PIDAIL_ACTION_CONTINUOUS, 2, la, 3, true, 1);
    pidail_dataset* b = dataset_make(3, PIDAIL_ACTION_CONTINUOUS, 2, lb, 1, true, 70);
    pidail_dataset* c = NULL;
    pidail_dataset* loaded;
    char dir[256], path[512];
    int stray = 0;
    fresh_dir(dir, sizeof dir, "replace");
    path_in(path, sizeof path, dir, "data.npz");
    REQUIRE_STATUS(pidail_dataset_save(a, path), PIDAIL_OK);
    CHECK(list_directory(dir, names, 1, &stray) == 1 && stray == 0);

    REQUIRE_STATUS(pidail_dataset_save(b, path), PIDAIL_OK); /* smaller: no stale tail */
    loaded = load_ok(path);
    CHECK(datasets_equal(loaded, b));
    CHECK(!datasets_equal(loaded, a));
    pidail_dataset_free(loaded);
    CHECK(list_directory(dir, names, 1, &stray) == 1 && stray == 0);

    /* A different kind and shape replaces it just as well. */
    REQUIRE_STATUS(pidail_dataset_create(&c, 9, PIDAIL_ACTION_DISCRETE, 3), PIDAIL_OK);
    REQUIRE_STATUS(pidail_dataset_save(c, path), PIDAIL_OK);
    loaded = load_ok(path);
    CHECK(datasets_equal(loaded, c));
    CHECK(view_of(loaded).obs_dim == 9);
    pidail_dataset_free(loaded);
    CHECK(list_directory(dir, names, 1, &stray) == 1 && stray == 0);

    /* A refused save (onto a directory elsewhere) leaves this file alone. */
    REQUIRE_STATUS(pidail_dataset_save(a, path), PIDAIL_OK);
    CHECK_STATUS(pidail_dataset_save(b, dir), PIDAIL_EINVAL);
    loaded = load_ok(path);
    CHECK(datasets_equal(loaded, a));
    pidail_dataset_free(loaded);
    CHECK(list_directory(dir, names, 1, &stray) == 1 && stray == 0);

    pidail_dataset_free(c);
    pidail_dataset_free(b);
    pidail_dataset_free(a);
}

/* A save that the system refuses halfway through writing (the file-size
 * limit is lowered below the new file's size, so write() fails with EFBIG)
 * returns PIDAIL_EIO and leaves the existing file byte for byte as it was,
 * with no temporary file left beside it. */
static void test_failed_save_keeps_existing_file(void) {
    static const int64_t small[] = {2};
    static const int64_t big[] = {400, 400, 400};
    static const char* const names[] = {"data.npz"};
    pidail_dataset* a = dataset_make(3, PIDAIL_ACTION_DISCRETE, 4, small, 1, true, 2);
    pidail_dataset* b = dataset_make(16, PIDAIL_ACTION_CONTINUOUS, 4, big, 3, true, 9);
    char dir[256], path[512];
    size_t before_size = 0, after_size = 0;
    unsigned char *before, *after;
    struct rlimit old_limit, low_limit;
    int stray = 0;
    fresh_dir(dir, sizeof dir, "refused");
    path_in(path, sizeof path, dir, "data.npz");
    REQUIRE_STATUS(pidail_dataset_save(a, path), PIDAIL_OK);
    before = read_bytes(path, &before_size);

    REQUIRE(getrlimit(RLIMIT_FSIZE, &old_limit) == 0);
    low_limit = old_limit;
    low_limit.rlim_cur = 16384; /* the new file needs about 100 KB */
    signal(SIGXFSZ, SIG_IGN);   /* get EFBIG from write() instead of the signal */
    REQUIRE(setrlimit(RLIMIT_FSIZE, &low_limit) == 0);
    CHECK_STATUS(pidail_dataset_save(b, path), PIDAIL_EIO);
    REQUIRE(setrlimit(RLIMIT_FSIZE, &old_limit) == 0);
    signal(SIGXFSZ, SIG_DFL);
    CHECK_MESSAGE_HAS("data.npz");

    after = read_bytes(path, &after_size);
    CHECK(after_size == before_size && memcmp(before, after, before_size) == 0);
    CHECK(list_directory(dir, names, 1, &stray) == 1 && stray == 0);
    free(before);
    free(after);
    pidail_dataset_free(b);
    pidail_dataset_free(a);
}

/* ---- pidail_dataset_load_def ---------------------------------------------- */

typedef struct padded_def {
    pidail_dataset_load_def def;
    unsigned char tail[32];
} padded_def;

static void expect_def_init_fails(padded_def* p, size_t size, pidail_status want, const char* fragment) {
    padded_def before;
    memset(p, 0x5A, sizeof *p);
    memcpy(&before, p, sizeof before);
    pidail_clear_error();
    CHECK_STATUS(pidail_dataset_load_def_init(&p->def, size), want);
    CHECK_MESSAGE_HAS("pidail_dataset_load_def_init");
    CHECK_MESSAGE_HAS(fragment);
    CHECK(memcmp(p, &before, sizeof *p) == 0); /* the def is not written */
}

static void test_def_init(void) {
    padded_def p;
    unsigned char tail[sizeof p.tail];
    pidail_dataset_load_def def;
    CHECK_STATUS(pidail_dataset_load_def_init(NULL, sizeof(pidail_dataset_load_def)), PIDAIL_EINVAL);
    CHECK_MESSAGE_HAS("def is NULL");
    expect_def_init_fails(&p, 0, PIDAIL_EDEF, "size is 0");
    expect_def_init_fails(&p, 1, PIDAIL_EDEF, "size is 1");
    expect_def_init_fails(&p, 3, PIDAIL_EDEF, "size is 3");
    expect_def_init_fails(&p, sizeof(pidail_dataset_load_def) - 1, PIDAIL_EDEF, "size is");
    expect_def_init_fails(&p, sizeof(pidail_dataset_load_def) + 1, PIDAIL_EDEF, "size is");
    expect_def_init_fails(&p, sizeof p, PIDAIL_EDEF, "size is");
    expect_def_init_fails(&p, SIZE_MAX, PIDAIL_EDEF, "size is");

    /* The exact size fills exactly that many bytes. */
    memset(&p, 0x5A, sizeof p);
    memcpy(tail, p.tail, sizeof tail);
    CHECK_STATUS(pidail_dataset_load_def_init(&p.def, sizeof p.def), PIDAIL_OK);
    CHECK(p.def.struct_size == sizeof p.def);
    CHECK(p.def.format == PIDAIL_FORMAT_AUTO);
    CHECK(p.def.memory_limit == 0);
    CHECK(p.def.max_episode_steps == 0);
    CHECK(memcmp(p.tail, tail, sizeof tail) == 0);

    /* The macro passes the size of what it points to. */
    memset(&def, 0x77, sizeof def);
    CHECK_STATUS(PIDAIL_DATASET_LOAD_DEF_INIT(&def), PIDAIL_OK);
    CHECK(def.struct_size == sizeof def);
    CHECK(def.format == PIDAIL_FORMAT_AUTO);
    CHECK(def.memory_limit == 0);
    CHECK(def.max_episode_steps == 0);
}

static void expect_load_def_fails(const char* path, const pidail_dataset_load_def* def, pidail_status want,
                                  const char* fragment) {
    pidail_dataset* out = SENTINEL_DATASET;
    pidail_clear_error();
    CHECK_STATUS(pidail_dataset_load(path, def, &out), want);
    CHECK_MESSAGE_HAS("pidail_dataset_load");
    CHECK_MESSAGE_HAS(fragment);
    CHECK(out == SENTINEL_DATASET);
}

static void test_load_defs(void) {
    static const int64_t lengths[] = {4, 4};
    pidail_dataset* ds = dataset_make(3, PIDAIL_ACTION_DISCRETE, 2, lengths, 2, true, 1);
    pidail_dataset* empty = NULL;
    pidail_dataset* out;
    pidail_dataset_load_def def;
    char dir[256], path[512], empty_path[512];
    fresh_dir(dir, sizeof dir, "defs");
    REQUIRE_STATUS(pidail_dataset_save(ds, path_in(path, sizeof path, dir, "data.npz")), PIDAIL_OK);

    /* Uninitialised (zeroed) and garbage sizes. */
    memset(&def, 0, sizeof def);
    expect_load_def_fails(path, &def, PIDAIL_EDEF, "struct_size is 0");
    REQUIRE_STATUS(PIDAIL_DATASET_LOAD_DEF_INIT(&def), PIDAIL_OK);
    def.struct_size = 3;
    expect_load_def_fails(path, &def, PIDAIL_EDEF, "struct_size is 3");
    def.struct_size = (uint32_t)sizeof def + 8;
    expect_load_def_fails(path, &def, PIDAIL_EDEF, "struct_size");
    def.struct_size = 0xFFFFFFFFu;
    expect_load_def_fails(path, &def, PIDAIL_EDEF, "struct_size");

    /* Out-of-range fields. */
    REQUIRE_STATUS(PIDAIL_DATASET_LOAD_DEF_INIT(&def), PIDAIL_OK);
    def.format = (pidail_file_format)4;
    expect_load_def_fails(path, &def, PIDAIL_EINVAL, "format is 4");
    def.format = (pidail_file_format)-1;
    expect_load_def_fails(path, &def, PIDAIL_EINVAL, "format is -1");
    REQUIRE_STATUS(PIDAIL_DATASET_LOAD_DEF_INIT(&def), PIDAIL_OK);
    def.max_episode_steps = -1;
    expect_load_def_fails(path, &def, PIDAIL_EINVAL, "max_episode_steps is -1");
    def.max_episode_steps = INT64_MIN;
    expect_load_def_fails(path, &def, PIDAIL_EINVAL, "max_episode_steps");

    /* NULL def and an initialised def are the defaults; a positive
       max_episode_steps is valid (it only matters for D4RL files). */
    out = NULL;
    CHECK_STATUS(pidail_dataset_load(path, NULL, &out), PIDAIL_OK);
    if (out != NULL) CHECK(datasets_equal(out, ds));
    pidail_dataset_free(out);
    REQUIRE_STATUS(PIDAIL_DATASET_LOAD_DEF_INIT(&def), PIDAIL_OK);
    def.max_episode_steps = 1000;
    out = NULL;
    CHECK_STATUS(pidail_dataset_load(path, &def, &out), PIDAIL_OK);
    if (out != NULL) CHECK(datasets_equal(out, ds));
    pidail_dataset_free(out);

    /* Memory limit: 16 bytes cannot hold 8 transitions; a generous one can. */
    REQUIRE_STATUS(PIDAIL_DATASET_LOAD_DEF_INIT(&def), PIDAIL_OK);
    def.memory_limit = 16;
    expect_load_def_fails(path, &def, PIDAIL_ENOMEM, "memory limit");
    def.format = PIDAIL_FORMAT_NPZ;
    expect_load_def_fails(path, &def, PIDAIL_ENOMEM, "16");
    def.memory_limit = (uint64_t)1 << 30;
    out = NULL;
    CHECK_STATUS(pidail_dataset_load(path, &def, &out), PIDAIL_OK);
    if (out != NULL) CHECK(datasets_equal(out, ds));
    pidail_dataset_free(out);
    /* An empty dataset needs no memory at all. */
    REQUIRE_STATUS(pidail_dataset_create(&empty, 3, PIDAIL_ACTION_DISCRETE, 2), PIDAIL_OK);
    REQUIRE_STATUS(pidail_dataset_save(empty, path_in(empty_path, sizeof empty_path, dir, "empty.npz")), PIDAIL_OK);
    def.memory_limit = 1;
    out = NULL;
    CHECK_STATUS(pidail_dataset_load(empty_path, &def, &out), PIDAIL_OK);
    if (out != NULL) CHECK(view_of(out).size == 0);
    pidail_dataset_free(out);

    pidail_dataset_free(empty);
    pidail_dataset_free(ds);
}

static void remove_root(void) {
    if (g_root[0] != '\0') remove_tree(g_root);
}

int main(void) {
    int status;
    snprintf(g_root, sizeof g_root, "/tmp/pidail-capi-files-XXXXXX");
    REQUIRE(mkdtemp(g_root) != NULL);
    atexit(remove_root); /* also when a REQUIRE stops the run */

    RUN(test_round_trip_discrete);
    RUN(test_round_trip_continuous);
    RUN(test_round_trip_empty);
    RUN(test_round_trip_keeps_gaps);
    RUN(test_relative_path);
    RUN(test_load_missing_file);
    RUN(test_load_directory_without_minari_data);
    RUN(test_load_malformed_files);
    RUN(test_forced_formats);
    RUN(test_null_and_empty_paths);
    RUN(test_save_into_missing_directory);
    RUN(test_save_onto_a_directory);
    RUN(test_save_replaces_existing_file);
    RUN(test_failed_save_keeps_existing_file);
    RUN(test_def_init);
    RUN(test_load_defs);
    pidail_dataset_free(NULL); /* a no-op */

    status = check_summary();
    remove_root();
    if (exists(g_root)) {
        fprintf(stderr, "could not remove %s\n", g_root);
        status = EXIT_FAILURE;
    }
    return status;
}
