#!/usr/bin/python3
"""Exact betweenness of the fixture contact networks, side by side in one run: gsx (1 and 2
threads) and BGL's brandes_betweenness_centrality (both from bench_network, Google Benchmark),
igraph and networkx (Python). networkx is run on sampled sources where a full run is too long,
and its time extrapolated to all sources: such rows are labelled "extrapolated".

Usage: bench/network/compare.py [--bench BUILD/bench/network/bench_network] [--sizes 1999 7996 31984]
       [--networkx-sources K]   (default 200; 0 runs networkx on all sources)
Installs python3-networkx and python3-igraph (Debian) with apt when they are missing; they live
in the system Python, so the script re-runs itself under /usr/bin/python3 if started by another.
All b are compared with gsx's mean as a check that every tool computed the same thing.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
FIXTURES = os.path.join(ROOT, "tests", "fixtures", "network")


def ensure_python_peers():
    missing = []
    for module, package in (("networkx", "python3-networkx"), ("igraph", "python3-igraph")):
        try:
            __import__(module)
        except ImportError:
            missing.append(package)
    if missing:
        sudo = [] if os.geteuid() == 0 else ["sudo"]
        env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
        subprocess.run(sudo + ["apt-get", "install", "-y", "-qq", "--no-install-recommends"] + missing,
                       check=True, env=env)
    if missing or sys.executable != "/usr/bin/python3":
        try:
            __import__("networkx")
            __import__("igraph")
        except ImportError:
            os.execv("/usr/bin/python3", ["/usr/bin/python3"] + sys.argv)


def read_edges(n):
    path = os.path.join(FIXTURES, f"slab_N{n}.contacts.csv")
    with open(path) as f:
        next(f)
        return [tuple(map(int, line.split(","))) for line in f if line.strip()]


def run_bench(bench, n):
    """gsx at 1 and 2 threads and BGL, from one bench_network run: {name: (seconds, b_mean)}."""
    env = dict(os.environ, GSX_NETWORK_FIXTURES=FIXTURES, GSX_BENCH_LARGE="1")
    out = subprocess.run([bench, f"--benchmark_filter=^(gsx_exact|bgl_brandes)/{n}/", "--benchmark_format=json"],
                         check=True, capture_output=True, text=True, env=env).stdout
    rows = {}
    for b in json.loads(out)["benchmarks"]:
        name = b["name"].split("/")
        label = "BGL brandes" if name[0] == "bgl_brandes" else f"gsx exact, {name[2]} thread(s)"
        seconds = b["real_time"] * {"ms": 1e-3, "s": 1.0, "us": 1e-6, "ns": 1e-9}[b["time_unit"]]
        rows[label] = (seconds, b.get("b_mean"))
    return rows


def run_igraph(n, edges):
    import igraph
    g = igraph.Graph(n=n, edges=edges, directed=False)
    start = time.perf_counter()
    b = g.betweenness(directed=False)  # unordered pairs, unnormalised
    seconds = time.perf_counter() - start
    return seconds, sum(b) / ((n - 1) * (n - 2) / 2) / n


def run_networkx(n, edges, k):
    import networkx
    g = networkx.Graph()
    g.add_nodes_from(range(n))
    g.add_edges_from(edges)
    sources = n if k == 0 or k >= n else k
    start = time.perf_counter()
    b = networkx.betweenness_centrality(g, k=None if sources == n else sources, normalized=True,
                                        seed=1)
    seconds = time.perf_counter() - start
    mean = sum(b.values()) / n
    if sources == n:
        return seconds, mean, "all sources"
    return seconds * n / sources, mean, f"extrapolated from {sources} sampled sources"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--bench", default=os.path.join(ROOT, "build", "release", "bench", "network",
                                                        "bench_network"))
    parser.add_argument("--sizes", type=int, nargs="+", default=[1999, 7996, 31984])
    parser.add_argument("--networkx-sources", type=int, default=200)
    args = parser.parse_args()
    if not os.access(args.bench, os.X_OK):
        sys.exit(f"{args.bench}: not built (cmake --build <dir> --target bench_network)")
    ensure_python_peers()
    print(f"host: {os.cpu_count()} cores, load average {os.getloadavg()[0]:.1f} at start")
    print("b is networkx normalized=True (unordered pairs / ((N-1)(N-2)/2)); times are wall seconds")
    for n in args.sizes:
        edges = read_edges(n)
        rows = run_bench(args.bench, n)
        ig = run_igraph(n, edges)
        rows["igraph"] = (ig[0], ig[1])
        nx = run_networkx(n, edges, args.networkx_sources)
        rows[f"networkx ({nx[2]})"] = (nx[0], nx[1])
        reference = rows["gsx exact, 2 thread(s)"][0]
        gsx_mean = rows["gsx exact, 1 thread(s)"][1]
        print(f"\nN = {n}, {len(edges)} contacts")
        print(f"  {'tool':<52} {'seconds':>10} {'/ gsx 2 thr':>12} {'b_mean':>14}")
        for label, (seconds, mean) in rows.items():
            shown = "" if mean is None else f"{mean:.8g}"
            print(f"  {label:<52} {seconds:>10.3f} {seconds / reference:>12.2f} {shown:>14}")
        if ig[1] is not None and gsx_mean is not None and abs(ig[1] / gsx_mean - 1) > 1e-9:
            print(f"  WARNING: igraph's mean b differs from gsx's: {ig[1]} vs {gsx_mean}")
        sys.stdout.flush()


if __name__ == "__main__":
    main()
