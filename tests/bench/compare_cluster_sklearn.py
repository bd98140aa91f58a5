"""pidail's k-means and agglomerative clustering against scikit-learn and fastcluster.

The anchors are what a Python user runs today: scikit-learn 1.2's KMeans
(algorithm="lloyd", k-means++ seeding, its default tol and max_iter) and
AgglomerativeClustering, fastcluster.linkage on the points, and
fastcluster.linkage_vector (memory-saving, Ward and single linkage only).
pidail runs through this checkout's Python package (bindings/python: cffi
over the cdef generated from the headers) on the built libpidail.so, with the
defaults of pidail_kmeans_def_init / pidail_agglomerative_def_init, on the
same float32 arrays (passed without a copy); the time is that of the
package's call, whose own work besides the C call is microseconds. Both use 2 threads (pidail: def.threads = 2; numpy, scikit-learn and
their BLAS/OpenMP: OMP_NUM_THREADS=2 and threadpoolctl). fastcluster is
single-threaded.

Data: Gaussian blobs, 50 centres uniform in [-10, 10]^d, every point a random
centre plus N(0, 1) noise, float32, from a fixed seed per shape. The parent
generates each array once into a temporary directory (on /dev/shm when there
is one); every measurement runs in its own child process that loads it, so
the peak memory of one case cannot hide another's. "extra MB" is the child's
peak resident memory during the timed calls minus its resident memory just
before them (Linux: VmHWM reset through /proc/self/clear_refs; elsewhere
ru_maxrss, which can over-count).

Per case: the time of each anchor and of pidail (best of --repeats runs when a
run is short), their ratio anchor/pidail, for k-means both inertias and their
relative difference (also of the mean inertia over --inertia-seeds seeds, run
untimed, since one seed's inertia is partly luck), for agglomerative clustering the adjusted Rand index of
pidail's labels at the n_clusters cut against scikit-learn's (or, where
scikit-learn is not run, fastcluster's tree cut with scipy's fcluster), and
the largest relative difference of the sorted merge heights against
fastcluster's dendrogram.

usage: /usr/bin/python3 tests/bench/compare_cluster_sklearn.py build/release/src/libpidail.so
           [--quick] [--large] [--skip-slow-sklearn] [--repeats N] [--only REGEX]
       /usr/bin/python3 tests/bench/compare_cluster_sklearn.py --anchors-only [...]
"""
import argparse
import json
import os
import pathlib
import re
import subprocess
import sys
import tempfile
import time

PACKAGE = str(pathlib.Path(__file__).resolve().parents[2] / "bindings" / "python")
THREADS = 2
SEED = 20261214
BLOB_CENTRES = 50
N_CLUSTERS_CUT = 50  # agglomerative cut: one cluster per blob
SHORT_RUN_S = 3.0    # runs shorter than this are repeated (best of --repeats)


# ---------------------------------------------------------------------------
# Cases
# ---------------------------------------------------------------------------

def kmeans_case(n, d, k, n_init, large=False, quick=False):
    return {"kind": "kmeans", "name": f"kmeans {n // 1000}k x {d}, k={k}, n_init={n_init}",
            "n": n, "d": d, "k": k, "n_init": n_init, "large": large, "quick": quick,
            "anchors": ["sklearn"]}


def agglo_case(n, d, linkage, anchors, quick=False, slow_sklearn=False):
    return {"kind": "agglomerative", "name": f"agglomerative {linkage}, {n // 1000}k x {d}, L2",
            "n": n, "d": d, "linkage": linkage, "n_clusters": N_CLUSTERS_CUT, "quick": quick,
            "slow_sklearn": slow_sklearn, "anchors": anchors, "large": False}


CASES = [
    kmeans_case(100_000, 8, 50, 1, quick=True),
    kmeans_case(100_000, 8, 50, 10),
    kmeans_case(100_000, 27, 100, 1),
    kmeans_case(1_000_000, 27, 100, 1, large=True),
    agglo_case(10_000, 8, "average", ["sklearn", "fastcluster.linkage"], quick=True),
    agglo_case(10_000, 8, "complete", ["sklearn", "fastcluster.linkage"]),
    agglo_case(10_000, 8, "ward", ["sklearn", "fastcluster.linkage", "fastcluster.linkage_vector"],
               quick=True),
    agglo_case(10_000, 8, "single", ["sklearn", "fastcluster.linkage", "fastcluster.linkage_vector"],
               quick=True),
    agglo_case(20_000, 8, "average", ["sklearn", "fastcluster.linkage"], slow_sklearn=True),
    agglo_case(100_000, 8, "single", ["fastcluster.linkage_vector"]),
    agglo_case(100_000, 8, "ward", ["fastcluster.linkage_vector"]),
]


def blobs(n, d):
    """The benchmark data: float32 Gaussian blobs, the same for every tool."""
    import numpy as np
    rng = np.random.default_rng([SEED, n, d])
    centres = rng.uniform(-10.0, 10.0, size=(BLOB_CENTRES, d))
    which = rng.integers(0, BLOB_CENTRES, size=n)
    x = centres[which] + rng.standard_normal((n, d))
    return np.ascontiguousarray(x, dtype=np.float32)


# ---------------------------------------------------------------------------
# Child side: one tool on one case, in a fresh process
# ---------------------------------------------------------------------------

def limit_threads_env():
    for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "BLIS_NUM_THREADS"):
        os.environ[var] = str(THREADS)


def rss_bytes():
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) * 1024
    return 0


class PeakMemory:
    """Peak resident memory of this process from now on, beyond what it holds now."""

    def __init__(self):
        self.reset_ok = False
        try:
            with open("/proc/self/clear_refs", "w") as f:
                f.write("5")  # reset VmHWM to the current RSS (Linux >= 4.0)
            self.reset_ok = True
        except OSError:
            pass
        self.base = rss_bytes()

    def extra_bytes(self):
        peak = 0
        if self.reset_ok:
            with open("/proc/self/status") as f:
                for line in f:
                    if line.startswith("VmHWM:"):
                        peak = int(line.split()[1]) * 1024
        else:
            import resource
            peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
        return max(0, peak - self.base)


def load_pidail(path):
    """This checkout's pidail package (bindings/python: cffi over the cdef generated from the
    headers), on the library at `path` whatever PIDAIL_LIBRARY says."""
    os.environ["PIDAIL_LIBRARY"] = os.path.abspath(path)
    sys.path.insert(0, PACKAGE)
    import pidail

    return pidail


class PidailError(Exception):
    pass


def check_defaults(pidail):
    """The library defaults the comparison relies on: scikit-learn's tol and max_iter, no standardising."""
    from pidail._options import make_def, read_def

    km = read_def(make_def("pidail_kmeans_def", {}, "kmeans")[0])
    agg = read_def(make_def("pidail_agglomerative_def", {}, "agglomerative")[0])
    if (km["max_iter"], km["tol"], km["standardize"], agg["standardize"]) != (300, 1e-4, False, False):
        raise PidailError(f"pidail's defaults are not the ones this comparison assumes (max_iter 300, tol 1e-4, "
                          f"no standardising): k-means {km}, agglomerative {agg}")


def pidail_runner(pidail, case, x, kmeans_algorithm, seed=0):
    import numpy as np

    if case["kind"] == "kmeans":
        options = dict(k=case["k"], n_init=case["n_init"], threads=THREADS, seed=seed, algorithm=kmeans_algorithm)

        def fit():
            return pidail.kmeans(x, **options)
    else:
        options = dict(metric="l2", linkage=case["linkage"], n_clusters=case["n_clusters"], threads=THREADS)

        def fit():
            return pidail.agglomerative(x, **options)

    def run():
        start = time.perf_counter()
        out = fit()
        return time.perf_counter() - start, out

    def result(out):
        if len(out) != x.shape[0]:
            raise PidailError(f"the clustering has {len(out)} labels, expected {x.shape[0]}")
        res = {"labels": np.array(out.labels), "clusters": out.count, "inertia": out.inertia}
        if case["kind"] == "agglomerative":
            res["heights"] = out.dendrogram[:, 2].copy()
        return res

    return run, result


def anchor_runner(tool, case, x, seed=0):
    import numpy as np

    if tool == "sklearn" and case["kind"] == "kmeans":
        from sklearn.cluster import KMeans

        def fit():
            return KMeans(n_clusters=case["k"], n_init=case["n_init"], algorithm="lloyd",
                          random_state=seed).fit(x)

        def result(m):
            return {"labels": m.labels_, "clusters": int(len(np.unique(m.labels_))),
                    "inertia": float(m.inertia_), "iterations": int(m.n_iter_)}
    elif tool == "sklearn":
        from sklearn.cluster import AgglomerativeClustering

        def fit():
            return AgglomerativeClustering(n_clusters=case["n_clusters"], linkage=case["linkage"]).fit(x)

        def result(m):
            return {"labels": m.labels_, "clusters": int(m.n_clusters_)}
    elif tool in ("fastcluster.linkage", "fastcluster.linkage_vector"):
        import fastcluster
        fn = fastcluster.linkage if tool == "fastcluster.linkage" else fastcluster.linkage_vector

        def fit():
            return fn(x, method=case["linkage"], metric="euclidean")

        def result(z):
            from scipy.cluster.hierarchy import fcluster
            labels = fcluster(z, case["n_clusters"], criterion="maxclust")
            return {"labels": labels, "clusters": int(len(np.unique(labels))), "heights": z[:, 2].copy()}
    else:
        raise ValueError(tool)

    def run():
        start = time.perf_counter()
        out = fit()
        return time.perf_counter() - start, out

    return run, result


def child_main(spec):
    limit_threads_env()
    import numpy as np
    from threadpoolctl import threadpool_limits

    case, tool = spec["case"], spec["tool"]
    reply = {"tool": tool}
    errors = (PidailError, ImportError, OSError)  # reported to the parent, which prints them per case
    try:
        x = np.load(spec["data"])
        if tool == "pidail":
            pidail = load_pidail(spec["lib"])
            errors += (pidail.Error,)
            check_defaults(pidail)
            run, result = pidail_runner(pidail, case, x, spec["kmeans_algorithm"])
        else:
            run, result = anchor_runner(tool, case, x)
        with threadpool_limits(limits=THREADS):
            mem = PeakMemory()
            times, out = [], None
            for _ in range(spec["repeats"]):
                out = None  # the previous run's result is freed before the next one starts
                elapsed, out = run()
                times.append(elapsed)
                if elapsed > SHORT_RUN_S:
                    break
            reply["extra_bytes"] = mem.extra_bytes()
            reply["memory_exact"] = mem.reset_ok
        reply["times"] = times
        res = result(out)
        # One seed's inertia is luck; the mean over several compares the
        # algorithms (untimed runs, seeds 1 .. N-1 besides the timed seed 0).
        seeds = spec.get("inertia_seeds", 1) if case["n"] <= 100_000 else min(3, spec.get("inertia_seeds", 1))
        if case["kind"] == "kmeans" and seeds > 1:
            inertias = [res["inertia"]]
            for seed in range(1, seeds):
                if tool == "pidail":
                    run_s, result_s = pidail_runner(pidail, case, x, spec["kmeans_algorithm"], seed)
                else:
                    run_s, result_s = anchor_runner(tool, case, x, seed)
                with threadpool_limits(limits=THREADS):
                    inertias.append(result_s(run_s()[1])["inertia"])
            reply["mean_inertia"] = float(np.mean(inertias))
            reply["inertia_sem"] = float(np.std(inertias, ddof=1) / np.sqrt(len(inertias)))
            reply["inertia_seeds"] = len(inertias)
        np.save(spec["labels_out"], res.pop("labels"))
        if "heights" in res:
            np.save(spec["heights_out"], res.pop("heights"))
        reply.update(res)
    except errors as e:
        reply["error"] = f"{type(e).__name__}: {e}"
    print(json.dumps(reply))


# ---------------------------------------------------------------------------
# Parent side
# ---------------------------------------------------------------------------

def run_child(spec):
    proc = subprocess.run([sys.executable, os.path.abspath(__file__), "--child", json.dumps(spec)],
                          capture_output=True, text=True)
    if proc.returncode != 0:
        how = f"killed by signal {-proc.returncode}" if proc.returncode < 0 else f"exit {proc.returncode}"
        tail = proc.stderr.strip().splitlines()[-5:]
        return {"tool": spec["tool"], "error": f"child {how}: " + " | ".join(tail)}
    return json.loads(proc.stdout.strip().splitlines()[-1])


def fmt_time(s):
    return f"{s:8.3f} s" if s < 100 else f"{s:8.1f} s"


def main():
    if len(sys.argv) >= 3 and sys.argv[1] == "--child":
        child_main(json.loads(sys.argv[2]))
        return

    ap = argparse.ArgumentParser(description="pidail clustering against scikit-learn and fastcluster",
                                 usage=__doc__.split("usage: ")[1])
    ap.add_argument("lib", nargs="?", help="path to libpidail.so (e.g. build/release/src/libpidail.so)")
    ap.add_argument("--anchors-only", action="store_true", help="run scikit-learn and fastcluster only")
    ap.add_argument("--quick", action="store_true",
                    help="a short subset (k-means 100k x 8 n_init=1; agglomerative 10k average/ward/single), "
                         "one run each")
    ap.add_argument("--large", action="store_true", help="add k-means 1M x 27, k=100")
    ap.add_argument("--skip-slow-sklearn", action="store_true",
                    help="do not run scikit-learn on agglomerative n=20k (about 36 s)")
    ap.add_argument("--repeats", type=int, default=None,
                    help="best of N runs for runs under %.0f s (default 3, 1 with --quick)" % SHORT_RUN_S)
    ap.add_argument("--only", metavar="REGEX", help="only cases whose name matches")
    ap.add_argument("--kmeans-algorithm", choices=["auto", "lloyd", "hamerly"], default="auto",
                    help="pidail's k-means iteration (default auto, the library default)")
    ap.add_argument("--inertia-seeds", type=int, default=20, metavar="N",
                    help="k-means: also compare the mean inertia over seeds 0 .. N-1 (untimed; default 20, "
                         "at most 3 above 100k points)")
    ap.add_argument("--json", metavar="FILE", help="also write every raw result to FILE")
    args = ap.parse_args()
    if not args.anchors_only and not args.lib:
        ap.error("give the path to libpidail.so, or --anchors-only")
    repeats = args.repeats or (1 if args.quick else 3)

    cases = [c for c in CASES if (not c["large"] or args.large) and (not args.quick or c["quick"])
             and (not args.only or re.search(args.only, c["name"]))]

    import numpy as np
    from sklearn.metrics import adjusted_rand_score
    import sklearn
    import fastcluster

    print(f"threads={THREADS}; scikit-learn {sklearn.__version__}, fastcluster {fastcluster.__version__}, "
          f"numpy {np.__version__}; best of {repeats} for runs under {SHORT_RUN_S:.0f} s; "
          f"memory = peak beyond the loaded data")
    if not args.anchors_only:
        print(f"pidail: {os.path.realpath(args.lib)} (k-means algorithm: {args.kmeans_algorithm})")

    results = []
    shm = "/dev/shm" if os.path.isdir("/dev/shm") else None
    with tempfile.TemporaryDirectory(prefix="pidail-cluster-bench-", dir=shm) as tmp:
        data_files = {}
        for case in cases:
            key = (case["n"], case["d"])
            if key not in data_files:
                data_files[key] = os.path.join(tmp, f"x_{key[0]}_{key[1]}.npy")
                np.save(data_files[key], blobs(*key))
            tools = [t for t in case["anchors"]
                     if not (t == "sklearn" and case.get("slow_sklearn") and args.skip_slow_sklearn)]
            if not args.anchors_only:
                tools.append("pidail")
            print(f"\n{case['name']}")
            runs = {}
            for tool in tools:
                tag = f"{len(results)}_{tool}"
                spec = {"case": case, "tool": tool, "data": data_files[key], "lib": args.lib,
                        "repeats": repeats, "kmeans_algorithm": args.kmeans_algorithm,
                        "inertia_seeds": args.inertia_seeds,
                        "labels_out": os.path.join(tmp, f"labels_{tag}.npy"),
                        "heights_out": os.path.join(tmp, f"heights_{tag}.npy")}
                r = run_child(spec)
                if "error" not in r:
                    r["best"] = min(r["times"])
                    r["labels"] = np.load(spec["labels_out"])
                    if os.path.exists(spec["heights_out"]):
                        r["heights"] = np.load(spec["heights_out"])
                runs[tool] = r
                print_run(case, tool, r, runs, adjusted_rand_score)
                sys.stdout.flush()
            if "pidail" in runs and "error" not in runs["pidail"]:
                best = runs["pidail"]["best"]
                ratios = [f"{t} {r['best'] / best:.2f}" for t, r in runs.items()
                          if t != "pidail" and "error" not in r]
                if ratios:
                    print(f"  {'anchor / pidail':<28}" + ", ".join(ratios))
            results.append({"case": case["name"],
                            "runs": {t: {k: v for k, v in r.items() if k not in ("labels", "heights")}
                                     for t, r in runs.items()}})
    if args.json:
        with open(args.json, "w") as f:
            json.dump(results, f, indent=1)


def print_run(case, tool, r, runs, ari):
    import numpy as np

    if "error" in r:
        print(f"  {tool:<28}ERROR {r['error']}")
        return
    mem = r["extra_bytes"] / 2**20
    line = f"  {tool:<28}{fmt_time(r['best'])}{mem:9.0f} MB{'' if r['memory_exact'] else '?'}"
    if len(r["times"]) > 1:
        line += f"  (of {len(r['times'])})"
    if case["kind"] == "kmeans":
        line += f"  inertia {r['inertia']:.6e}"
        if "iterations" in r:
            line += f"  ({r['iterations']} iterations)"
        if tool == "pidail" and "sklearn" in runs and "error" not in runs["sklearn"]:
            ref = runs["sklearn"]["inertia"]
            line += f"  rel. diff vs sklearn {(r['inertia'] - ref) / ref:+.2e}"
            line += f"  ARI vs sklearn {ari(runs['sklearn']['labels'], r['labels']):.4f}"
            if "mean_inertia" in r and "mean_inertia" in runs["sklearn"]:
                ref = runs["sklearn"]["mean_inertia"]
                sem = runs["sklearn"]["inertia_sem"]
                line += (f"\n  {'':<28}mean inertia over {r['inertia_seeds']} seeds {r['mean_inertia']:.6e}"
                         f" (s.e. {r['inertia_sem']:.1e}) vs sklearn {ref:.6e} (s.e. {sem:.1e}):"
                         f" rel. diff {(r['mean_inertia'] - ref) / ref:+.2e}")
    else:
        line += f"  {r['clusters']} clusters"
        if tool == "pidail":
            for ref_tool in ("sklearn", "fastcluster.linkage_vector", "fastcluster.linkage"):
                ref = runs.get(ref_tool)
                if ref and "error" not in ref:
                    line += f"  ARI vs {ref_tool} {ari(ref['labels'], r['labels']):.4f}"
                    break
            for ref_tool in ("fastcluster.linkage", "fastcluster.linkage_vector"):
                ref = runs.get(ref_tool)
                if ref and "error" not in ref and "heights" in r:
                    a, b = np.sort(ref["heights"]), np.sort(r["heights"])
                    rel = np.max(np.abs(a - b) / np.maximum(np.abs(a), 1e-12))
                    line += f"  heights max rel. diff vs {ref_tool.split('.')[-1]} {rel:.1e}"
                    break
    print(line)


if __name__ == "__main__":
    main()
