"""Where a batch runs: a LocalCluster of worker processes (the default), or a running cluster.

Local workers are separate processes with one thread each (the stages are numpy, numba and
MuJoCo bound and hold the GIL much of the time); numba's and Mesa llvmpipe's thread pools get
one thread too, as dask does for OpenMP and BLAS, so N workers use N cores, and dask's
statistical profiler is off in them (it has no dashboard to serve). They start with
dask's ``spawn`` method (the default; ``forkserver`` is also kept, ``fork`` is replaced by
``spawn``) because numba's OpenMP layer dies in forked children. Each worker's memory is bounded by ``memory_limit``: dask's nanny
pauses a worker at 80 % of it and restarts it at 95 %; the task it was running goes to another
worker, and a task that kills ``distributed.scheduler.allowed-failures + 1`` workers (default
4) becomes that scenario's error row instead of sinking the batch.

A remote cluster (``dask scheduler`` / ``dask worker tcp://HOST:8786``) needs, on every worker,
the same hhtsim version (``pip install hhtsim``) and the data root, cache and output folders
at the same paths (a shared file system): :func:`check_workers` has every worker confirm the
version, the data root, every scenario file, the client's cache (the same folder: a marker
file's token) and OUTDIR, both writable, before any scenario is sent. :class:`WorkerSetup`
gives external workers the local cluster's one-thread numba and llvmpipe.
"""

from __future__ import annotations

import logging
import os
import re
from contextlib import contextmanager
from dataclasses import dataclass

from distributed.diagnostics.plugin import WorkerPlugin

from .._version import __version__
from ..errors import HHTSimError, ParameterError

__all__ = [
    "ClusterInfo",
    "WorkerSetup",
    "cache_token",
    "check_scheduler_address",
    "check_workers",
    "client_info",
    "default_memory_per_worker",
    "open_client",
    "parse_memory",
]

_ADDRESS = re.compile(r"^(tcp|tls|ucx|inproc)://[^\s/:]+(:\d+)?$|^[^\s/:]+:\d+$")
_UNITS = {"": 1, "B": 1, "KB": 10**3, "MB": 10**6, "GB": 10**9, "TB": 10**12,
          "KIB": 2**10, "MIB": 2**20, "GIB": 2**30, "TIB": 2**40}
#: Per-worker memory bound when none is given: a share of this machine's memory, at most this.
DEFAULT_MEMORY_CAP = 6 * 10**9


@dataclass(frozen=True)
class ClusterInfo:
    """What the batch ran on (recorded in the report)."""

    kind: str  # "local" or "remote"
    address: str
    n_workers: int
    threads: int
    memory_per_worker: int | None  # bytes; None when the cluster sets no bound

    def describe(self) -> str:
        mem = "unbounded" if not self.memory_per_worker else f"{self.memory_per_worker / 1e9:.1f} GB"
        return (f"{self.kind} cluster {self.address}: {self.n_workers} worker(s), "
                f"{self.threads} thread(s), memory per worker {mem}")


def parse_memory(text: str | int, flag: str = "--memory-per-worker") -> int:
    """``"4GB"``, ``"3.5 GiB"``, ``"800MB"`` or a byte count -> bytes."""
    if isinstance(text, int):
        n = text
    else:
        m = re.fullmatch(r"\s*([0-9]*\.?[0-9]+)\s*([KMGT]?I?B?)\s*", str(text).upper())
        if not m:
            raise ParameterError(f"{flag} {text}: use a size such as 4GB, 3.5GiB or 800MB")
        n = int(float(m.group(1)) * _UNITS[m.group(2)])
    if n < 100 * 10**6:
        raise ParameterError(f"{flag} {text}: at least 100MB per worker")
    import psutil

    total = psutil.virtual_memory().total
    if n > total:  # a bound the machine cannot honour would let a worker swap it to a halt
        raise ParameterError(f"{flag} {text}: more than this machine's memory "
                             f"({total / 2**30:.1f} GiB); give at most that per worker")
    return n


def default_memory_per_worker(n_workers: int) -> int:
    """80 % of this machine's memory shared by the workers, capped at 6 GB each."""
    import psutil

    return int(min(DEFAULT_MEMORY_CAP, 0.8 * psutil.virtual_memory().total / max(1, n_workers)))


def check_scheduler_address(address: str, flag: str = "--scheduler") -> str:
    if not _ADDRESS.match(address):
        raise ParameterError(f"{flag} {address}: use an address such as tcp://HOST:8786")
    return address


CACHE_MARKER = ".hhtsim-cache-id"


def cache_token(cache_dir: str | os.PathLike) -> str:
    """The cache folder's identity: a random token in its marker file (made on first use), so
    a worker can tell the client's cache from a folder of the same name of its own."""
    import uuid

    from ..io.atomic import atomic_write_text

    marker = os.path.join(cache_dir, CACHE_MARKER)
    try:
        with open(marker, encoding="utf-8") as fh:
            token = fh.read().strip()
    except FileNotFoundError:
        token = ""
    if not token:
        token = uuid.uuid4().hex
        atomic_write_text(marker, token + "\n")
    return token


def _writable(folder: str) -> bool:
    import tempfile

    try:
        fd, probe = tempfile.mkstemp(prefix=".hhtsim-probe-", dir=folder)
    except OSError:
        return False
    os.close(fd)
    os.unlink(probe)
    return True


def _read_text(path: str) -> str | None:
    try:
        with open(path, encoding="utf-8") as fh:
            return fh.read()
    except OSError:
        return None


def _worker_check(data_root, paths, cache_dir, token, out_dir, marker, marker_text):
    """Run on each worker (imported there by reference, so ``__version__`` is the worker's):
    what the batch needs there, as a list of problems (empty: all well)."""
    problems = []
    if data_root is not None and not os.path.isdir(data_root):
        problems.append(f"does not see --data {data_root}; mount the data root at the same path on every worker")
    unread = [p for p in paths if not os.access(p, os.R_OK)]
    if unread:
        problems.append(f"cannot read {len(unread)} of the {len(paths)} scenario files (e.g. {unread[0]}); "
                        "put them in a folder every worker sees at the same path")
    if cache_dir is not None:
        if _read_text(os.path.join(cache_dir, CACHE_MARKER)) != token + "\n":
            problems.append(f"sees another --cache {cache_dir} than this client (its {CACHE_MARKER} differs or "
                            "is missing); give a folder shared by every worker at the same path")
        elif not _writable(cache_dir):
            problems.append(f"cannot write in --cache {cache_dir}; make it writable for the workers' user")
    if _read_text(marker) != marker_text:
        problems.append(f"does not see OUTDIR {out_dir} of this client; give an -o shared by every worker "
                        "at the same path")
    elif not _writable(os.path.join(out_dir)):
        problems.append(f"cannot write in OUTDIR {out_dir}; make it writable for the workers' user")
    return {"version": __version__, "pid": os.getpid(), "problems": problems}


def check_workers(client, settings, jobs, out_dir, marker, where: str | None = None) -> None:
    """Have every worker confirm, before any scenario is sent: the same hhtsim version, the data
    root, every scenario file, the client's cache (by its marker token) and OUTDIR (by the run's
    live ``marker`` file), both writable.

    Raises
    ------
    HHTSimError
        Naming the worker, what it lacks and how to fix it (``where``: ``--scheduler ADDRESS``).
    """
    where = f"--scheduler {where}" if where else "the cluster"
    token = cache_token(settings.cache_dir) if settings.cache_dir else None
    marker = os.fspath(marker)
    try:
        found = client.run(_worker_check, settings.data_root, [j.path for j in jobs], settings.cache_dir,
                           token, os.fspath(out_dir), marker, _read_text(marker))
    except Exception as exc:  # noqa: BLE001 - a worker without hhtsim fails in any way
        raise HHTSimError(f"{where}: a worker cannot run hhtsim ({exc}); "
                          f"install hhtsim {__version__} on every worker") from None
    for worker, info in sorted(found.items()):
        if info["version"] != __version__:
            raise HHTSimError(f"{where}: worker {worker} has hhtsim {info['version']}, "
                              f"this client {__version__}; install the same version on every worker")
        if info["problems"]:
            raise HHTSimError(f"{where}: worker {worker} {info['problems'][0]}")


#: BVH files a batch worker keeps parsed (a sweep's scenarios share their dances).
KEEP_FILES = 8


class WorkerSetup(WorkerPlugin):
    """Worker plugin (registered with the client, so restarted workers get it too):

    - Ctrl-C in a terminal reaches the workers as well (same process group); the client alone
      handles it (keeps the results, closes the cluster), so workers ignore SIGINT;
    - workers print no progress lines: the client's bar over scenarios is the progress;
    - numba and Mesa llvmpipe get one thread per worker process, as on the local cluster
      (an external ``dask worker`` would otherwise run numba with a thread per core in each
      of its processes), unless the worker's environment sets them;
    - the worker keeps the last ``KEEP_FILES`` BVH files it parsed
      (:func:`hhtsim.io.bvh.keep_parsed`): the scenarios of a sweep read the same dances.
    """

    name = "hhtsim-worker-setup"

    def setup(self, worker):
        import signal
        import threading

        from .. import _progress

        _progress.set_enabled(False)
        # read by numba and llvmpipe when first imported, which is in the first stage
        os.environ.update(_one_thread_env())
        from ..io.bvh import keep_parsed

        keep_parsed(KEEP_FILES)
        if threading.current_thread() is threading.main_thread():
            signal.signal(signal.SIGINT, signal.SIG_IGN)


def client_info(client, kind: str = "remote", address: str | None = None) -> ClusterInfo:
    """A :class:`ClusterInfo` of the cluster behind ``client`` (as it is now)."""
    workers = client.scheduler_info()["workers"]
    limits = {w.get("memory_limit") or None for w in workers.values()}
    return ClusterInfo(kind, address or client.scheduler.address, len(workers),
                       sum(w["nthreads"] for w in workers.values()),
                       limits.pop() if len(limits) == 1 else None)


#: Thread pools of the libraries the stages use; dask already sets OMP, MKL and OpenBLAS to 1.
_THREAD_VARS = ("NUMBA_NUM_THREADS", "LP_NUM_THREADS")


def _one_thread_env() -> dict:
    """One thread per worker process (more workers, not more threads), unless set already."""
    return {k: os.environ.get(k, "1") for k in _THREAD_VARS}


#: The local workers' dask settings (passed to them by their nannies). No statistical profiler:
#: it serves the dashboard, which a local batch cluster has not, and it samples the task's stack
#: every 10 ms from the worker's event loop, holding the GIL the stages need (measured: the
#: event loop's CPU time fell from 4.5 % to 1.8 % of the task's).
_LOCAL_WORKER_CONFIG = {"distributed.worker.profile.enabled": False}


def _start_method() -> str:
    import dask

    method = dask.config.get("distributed.worker.multiprocessing-method", "spawn")
    return method if method in ("spawn", "forkserver") else "spawn"


@contextmanager
def open_client(*, workers: int | None = None, scheduler: str | None = None,
                memory_per_worker: int | None = None, connect_timeout_s: float = 10.0):
    """A dask ``Client`` for a batch, and a :class:`ClusterInfo`; closed on exit.

    Parameters
    ----------
    workers : int, optional
        Local worker processes (default: the number of CPU cores). Ignored with ``scheduler``.
    scheduler : str, optional
        Address of a running scheduler (``tcp://HOST:8786``).
    memory_per_worker : int, optional
        Bytes; local default :func:`default_memory_per_worker`.
    connect_timeout_s : float
        How long to try to reach the scheduler and to wait for its first worker.
    """
    import dask
    from distributed import Client, LocalCluster

    if scheduler is not None:
        check_scheduler_address(scheduler)
        try:
            client = Client(scheduler, timeout=f"{connect_timeout_s}s")
        except (OSError, TimeoutError) as exc:
            raise HHTSimError(f"--scheduler {scheduler}: cannot connect within {connect_timeout_s:g} s "
                              f"({type(exc).__name__}); is `dask scheduler` running there?") from None
        try:
            try:
                client.wait_for_workers(1, timeout=connect_timeout_s)
            except TimeoutError:
                raise HHTSimError(f"--scheduler {scheduler}: no worker joined within {connect_timeout_s:g} s; "
                                  f"start some with `dask worker {scheduler}`") from None
            yield client, client_info(client, "remote", scheduler)
        finally:
            client.close()
        return

    n = workers or os.cpu_count() or 1
    mem = memory_per_worker or default_memory_per_worker(n)
    with dask.config.set({"distributed.worker.multiprocessing-method": _start_method(), **_LOCAL_WORKER_CONFIG}), \
            _held_sigint(), _sigint_blocked_in_new_threads():
        cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, host="127.0.0.1",
                               memory_limit=mem, dashboard_address=None,
                               # what goes wrong becomes a row or an incident; the workers' own
                               # "Compute Failed" and, after Ctrl-C, the heartbeat errors of a
                               # worker still in a long stage while the scheduler closes, are noise
                               silence_logs=logging.CRITICAL,
                               # no dashboard; its HTTP routes on a free loopback port (not 8787)
                               scheduler_kwargs={"dashboard_address": "127.0.0.1:0"},
                               env=_one_thread_env())
    try:
        with _held_sigint():
            client = Client(cluster)
        try:
            yield client, ClusterInfo("local", cluster.scheduler_address, n, n, mem)
        finally:
            with _held_sigint(), _quiet_logs():
                client.close()
    finally:
        with _held_sigint(), _quiet_logs():
            cluster.close()


@contextmanager
def _held_sigint():
    """Ctrl-C while the cluster starts or closes is held and passed on afterwards: raised in
    the middle of either it leaves a half-made cluster whose threads and processes print
    tracebacks and hold the exit for seconds. Both take a second or two."""
    import signal
    import threading

    if threading.current_thread() is not threading.main_thread():
        yield
        return
    got = []
    previous = signal.signal(signal.SIGINT, lambda signum, frame: got.append(signum))
    try:
        yield
    finally:
        # None: a handler not set from Python, which cannot be put back from here
        signal.signal(signal.SIGINT, signal.default_int_handler if previous is None else previous)
        if got:
            if callable(previous):
                previous(signal.SIGINT, None)  # the batch's handler (sets its stop flag) or the default
            elif previous == signal.SIG_DFL:
                raise KeyboardInterrupt


@contextmanager
def _sigint_blocked_in_new_threads():
    """Block SIGINT in the threads made while the LocalCluster starts, and so in its worker
    processes (a signal mask survives fork and exec).

    A terminal's Ctrl-C goes to the whole process group; a worker that got it while importing,
    or before :class:`WorkerSetup` made it ignore SIGINT, died with a traceback and the
    cluster with "Nanny failed to start worker process". The cluster's event-loop thread is
    made here and inherits the mask, and so do the threads it makes later to start (and
    restart) workers, so the workers never see SIGINT. This thread's mask is restored after.
    """
    import signal
    import threading

    if not hasattr(signal, "pthread_sigmask") or threading.current_thread() is not threading.main_thread():
        yield
        return
    # multiprocessing's resource tracker, started with the first spawned worker, blocks and
    # then *unblocks* SIGINT in the thread starting it (the event loop's); started here first,
    # it is not started there
    from multiprocessing import resource_tracker

    resource_tracker.ensure_running()
    old = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, old)


_NOISY_LOGGERS = ("distributed", "tornado", "asyncio")


@contextmanager
def _quiet_logs():
    """No shutdown chatter: workers the nanny has to kill, or that lose the scheduler first,
    log warnings and comm errors that mean nothing once the batch is over."""
    loggers = [logging.getLogger(n) for n in _NOISY_LOGGERS]
    levels = [lg.level for lg in loggers]
    for lg in loggers:
        lg.setLevel(logging.CRITICAL)
    try:
        yield
    finally:
        for lg, level in zip(loggers, levels):
            lg.setLevel(level)
