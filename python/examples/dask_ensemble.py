"""One fvk-sce ensemble spread over Dask workers and merged exactly.

Each task simulates a range of runs of the same seed (``first_run``, ``runs``) and returns its
checkpoint (bytes: ``simulate(..., checkpoint=True)["checkpoint"]``); ``fvk_sce.merge`` combines
them into the statistics of one ``simulate(runs=R)``, bit for bit (python/tests/test_dask.py
checks it against a LocalCluster with 2 workers). Run it here with

    python python/examples/dask_ensemble.py            # LocalCluster, 2 worker processes

The same ``ensemble`` function runs unchanged on a Slurm cluster through dask-jobqueue
(``pip install dask-jobqueue``; docs/cluster.md, "Dask"): only the cluster object changes,

    from dask_jobqueue import SLURMCluster
    cluster = SLURMCluster(
        cores=2, processes=1, memory="2GB", walltime="02:00:00",
        # account="myproject", queue="standard",          # site-specific
        job_script_prologue=["export RAYON_NUM_THREADS=2"],
    )
    cluster.scale(jobs=4)                                  # 4 Slurm jobs = 4 workers
    client = Client(cluster)

Each worker runs one task at a time (one thread per worker process: a task's runs already use
every core of the worker through the library's own threads, RAYON_NUM_THREADS of them).

Dask retries a task whose worker died from its start: a task should be short compared with a
worker's walltime. For long runs, the Slurm array scripts (docs/slurm/) checkpoint and resume.
"""

import fvk_sce

# The ensemble: N = 8 at g = 0.1 with the accurate integrator (docs/benchmarks.md), short enough
# for a laptop. The paper's size is n=20, dt=4e-6, steps=1e6.
PARAMS = dict(g=0.1, n=8, dt=1e-4, steps=20_000, integrator="exp-lm", seed=1)


def run_range(first_run, runs, params):
    """One task: runs first_run .. first_run + runs - 1 of the seed; its checkpoint as bytes."""
    r = fvk_sce.simulate(
        **params, runs=runs, first_run=first_run, checkpoint=True, progress=False
    )
    return r["checkpoint"]


def ensemble(client, params, runs, runs_per_task):
    """``runs`` runs in tasks of ``runs_per_task`` (the last may be shorter) on ``client``'s
    workers, merged: equal to ``fvk_sce.simulate(**params, runs=runs)`` bit for bit, whatever
    the split and the number of workers."""
    firsts = list(range(0, runs, runs_per_task))
    sizes = [min(runs_per_task, runs - f) for f in firsts]
    futures = client.map(run_range, firsts, sizes, params=params)
    return fvk_sce.merge(client.gather(futures))


def main():
    from dask.distributed import Client, LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1) as cluster, Client(cluster) as client:
        r = ensemble(client, PARAMS, runs=8, runs_per_task=2)
    ray = r["angles"][0]
    print(f"{r['runs']} runs of {r['steps']} steps merged from 4 tasks on 2 workers")
    print(" |n|        S     S_err     S_sce")
    for n, s, e, p in zip(ray["n"], ray["S"], ray["S_err"], ray["S_sce"]):
        print(f"{n:4.1f}  {s:8.5f}  {e:8.5f}  {p:8.5f}")


if __name__ == "__main__":
    main()
