"""Dask driver of `cosim place`: runs shards of layouts as `cosim place eval` subprocesses on
the workers of a Dask distributed cluster.

Started by `cosim place run|resume|count --dask-scheduler ADDR | --dask-local N` (which writes
this file next to the campaign). Protocol on stdin/stdout, one line each:

    -> READY                        (cluster connected)
    <- RUN <request>\t<folder>      request: line 1 = the eval command (tab-separated),
                                    then one shard per line (layouts separated by ';')
    -> DONE                         <folder>/shard-<k>.txt (eval output) or shard-<k>.err
    <- QUIT

A shard is a pure function of its command line, so running it twice (a worker died, a retry)
gives the same bytes. Progress goes to stderr.
"""

import argparse
import os
import subprocess
import sys
import time
import uuid


def run_shard(argv, layouts):
    """Run one shard on a worker; raise on a non-zero exit (Dask then retries it)."""
    p = subprocess.run(argv + ["--layouts", layouts], capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError(
            "exit %d of %s: %s" % (p.returncode, " ".join(argv[:3]), p.stderr.strip()[-2000:])
        )
    return p.stdout


def write_atomic(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def main():
    ap = argparse.ArgumentParser()
    g = ap.add_mutually_exclusive_group(required=True)
    g.add_argument("--scheduler")
    g.add_argument("--local", type=int)
    ap.add_argument("--retries", type=int, default=2)
    a = ap.parse_args()
    from dask.distributed import Client, LocalCluster, as_completed

    cluster = None
    if a.local is not None:
        cluster = LocalCluster(
            n_workers=a.local,
            threads_per_worker=1,
            processes=True,
            dashboard_address=None,
            silence_logs=30,
        )
        client = Client(cluster)
    else:
        client = Client(a.scheduler)
    print("dask: %s" % client, file=sys.stderr, flush=True)
    print("READY", flush=True)
    for line in sys.stdin:
        line = line.rstrip("\n")
        if line == "QUIT" or not line:
            break
        if not line.startswith("RUN "):
            print("FAIL unknown request %r" % line, flush=True)
            continue
        request, folder = line[4:].split("\t")
        with open(request) as f:
            rows = f.read().splitlines()
        argv = rows[0].split("\t")
        shards = [r for r in rows[1:] if r]
        tag = uuid.uuid4().hex[:8]
        t0 = time.time()
        futures = {}
        for k, s in enumerate(shards):
            fut = client.submit(
                run_shard, argv, s, key="place-%s-%d" % (tag, k), pure=False, retries=a.retries
            )
            futures[fut] = k
        done = 0
        for fut in as_completed(futures):
            k = futures[fut]
            try:
                write_atomic(os.path.join(folder, "shard-%d.txt" % k), fut.result())
            except Exception as e:  # recorded, never dropped
                write_atomic(os.path.join(folder, "shard-%d.err" % k), "%s: %s" % (type(e).__name__, e))
            done += 1
            print(
                "dask: shard %d/%d done (%.1f s)" % (done, len(shards), time.time() - t0),
                file=sys.stderr,
                flush=True,
            )
        print("DONE", flush=True)
    client.close()
    if cluster is not None:
        cluster.close()


if __name__ == "__main__":
    main()
