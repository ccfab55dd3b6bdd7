"""Hand work to a Dask cluster: a scheduler's address, or a LocalCluster of N processes.

`verify` and `simulate` take any `concurrent.futures.Executor`; this module makes one out of
a Dask cluster, with every wait bounded, so a cluster that is unreachable, has no workers or
disappears mid-run ends in one `ClusterError` line instead of a hang. A worker that dies is
Dask's to handle: the scheduler runs its tasks again on the others (a task that kills
`ALLOWED_FAILURES` workers in a row is reported). Dask is imported here only, and only when
a cluster is asked for, so a command without one does not pay for it at start-up.
"""

from __future__ import annotations

import contextlib
import importlib
import logging
import re
import threading
import time
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import Executor, Future
from dataclasses import dataclass
from typing import Any, TypeVar

from ecssgyro.core.errors import EcssGyroError
from ecssgyro.core.version import __version__

T = TypeVar("T")

#: Seconds to reach the scheduler, and to wait for its first worker.
CONNECT_TIMEOUT = 10.0
#: Seconds the client may spend reconnecting to a scheduler it lost before it gives up.
LOST_TIMEOUT = 10.0
#: Workers a task may take down with it before it is reported instead of run again.
ALLOWED_FAILURES = 3
#: Seconds to fetch a finished task's result (outcomes are small).
FETCH_TIMEOUT = 60.0
#: How often a wait for a result looks at the scheduler connection, s.
_POLL = 0.5

_ADDRESS = re.compile(r"^(tcp|tls|ws|wss|ucx)://[^\s/:]+(:\d+)?$")
_LOCAL = re.compile(r"^local:(\d+)$")


class ClusterError(EcssGyroError):
    """A cluster that cannot take the work: unreachable, without workers, lost mid-run."""


@dataclass(frozen=True)
class Scheduler:
    """Where the work goes: a running scheduler's address, or `workers` local processes."""

    address: str | None = None
    workers: int | None = None

    def __str__(self) -> str:
        return self.address or f"a local cluster of {self.workers} worker processes"


def parse_scheduler(text: str) -> Scheduler:
    """'tcp://host:8786' or 'local:N'."""
    local = _LOCAL.match(text.strip())
    if local:
        workers = int(local.group(1))
        if workers < 1:
            raise ClusterError(
                f"{text}: a local cluster needs at least one worker",
                hint="write local:2 for two worker processes",
                setting="scheduler",
            )
        return Scheduler(workers=workers)
    if _ADDRESS.match(text.strip()):
        return Scheduler(address=text.strip())
    raise ClusterError(
        f"scheduler {text!r} is neither a Dask scheduler address nor local:N",
        hint="write tcp://HOST:8786 for a running scheduler, or local:2 for two local workers",
        setting="scheduler",
    )


@contextlib.contextmanager
def cluster_executor(
    scheduler: Scheduler,
    *,
    connect_timeout: float = CONNECT_TIMEOUT,
    lost_timeout: float = LOST_TIMEOUT,
) -> Iterator[ClusterExecutor]:
    """An executor on the cluster, closed (and a local cluster shut down) on leaving."""
    import dask

    distributed: Any = importlib.import_module("distributed")

    # The client's and the scheduler's warnings about lost workers and reconnects would
    # drown the one line this module says instead.
    for name in ["tornado", *logging.root.manager.loggerDict]:
        if name.split(".")[0] in ("distributed", "tornado"):
            logging.getLogger(name).setLevel(logging.CRITICAL)
    settings = {
        "distributed.comm.timeouts.connect": f"{connect_timeout}s",
        "distributed.comm.timeouts.tcp": f"{max(connect_timeout, 30.0)}s",
        "distributed.scheduler.allowed-failures": ALLOWED_FAILURES,
    }
    with dask.config.set(settings), contextlib.ExitStack() as stack:
        if scheduler.workers is not None:
            cluster = stack.enter_context(
                distributed.LocalCluster(
                    n_workers=scheduler.workers,
                    threads_per_worker=1,
                    processes=True,
                    dashboard_address=None,
                    silence_logs=logging.CRITICAL,
                )
            )
            address = cluster.scheduler_address
        else:
            assert scheduler.address is not None
            address = scheduler.address
        try:
            client = stack.enter_context(
                distributed.Client(address, timeout=connect_timeout, set_as_default=False)
            )
        except (OSError, TimeoutError) as error:
            raise ClusterError(
                f"cannot reach the Dask scheduler at {address} within {connect_timeout:g} s "
                f"({type(error).__name__})",
                hint="start it (dask scheduler) or check the address and the network",
                setting="scheduler",
            ) from None
        executor = ClusterExecutor(client, str(scheduler), lost_timeout)
        executor.wait_for_workers(connect_timeout)
        yield executor


class ClusterExecutor(Executor):
    """A Dask client as a `concurrent.futures.Executor`, with bounded waits: results come
    back in the order asked, and a lost scheduler is an error, not a hang."""

    def __init__(self, client: Any, where: str, lost_timeout: float) -> None:
        self.client = client
        self.where = where
        self.lost_timeout = lost_timeout
        self._away_since: float | None = None  # when the client last lost its scheduler

    def wait_for_workers(self, timeout: float) -> None:
        """At least one worker, each running this version of ecssgyro."""
        try:
            self.client.wait_for_workers(1, timeout=timeout)
        except (OSError, TimeoutError):
            raise ClusterError(
                f"the Dask scheduler at {self.where} has no worker after {timeout:g} s",
                hint="start workers (dask worker ADDRESS) for the scheduler",
                setting="scheduler",
            ) from None
        versions = self.client.run(_worker_version)
        wrong = sorted(f"{worker} ({v})" for worker, v in versions.items() if v != __version__)
        if wrong:
            raise ClusterError(
                f"workers of {self.where} do not run ecssgyro {__version__}: {', '.join(wrong)}",
                hint="install the same ecssgyro on every worker, so their results are this run's",
            )

    def submit(self, fn: Callable[..., T], /, *args: Any, **kwargs: Any) -> Future[T]:
        future: Future[T] = Future()
        dask_future = self.client.submit(fn, *args, pure=False, **kwargs)

        def done(finished: Any) -> None:
            try:
                future.set_result(finished.result())
            except BaseException as error:
                future.set_exception(error)

        dask_future.add_done_callback(done)
        return future

    def map(
        self,
        fn: Callable[..., T],
        *iterables: Iterable[Any],
        timeout: float | None = None,
        chunksize: int = 1,
    ) -> Iterator[T]:
        """All calls submitted at once; their results in order as each arrives."""
        calls = list(zip(*iterables, strict=True))
        futures = (
            self.client.map(fn, *map(list, zip(*calls, strict=True)), pure=False) if calls else []
        )
        return self._results(futures, [call[0] if call else None for call in calls], timeout)

    def _results(self, futures: list[Any], firsts: list[Any], timeout: float | None) -> Iterator[T]:
        start = time.monotonic()
        try:
            for future, first in zip(futures, firsts, strict=True):
                finished = threading.Event()
                future.add_done_callback(lambda _, event=finished: event.set())
                while not finished.wait(_POLL):
                    self._check_connected()
                    if timeout is not None and time.monotonic() - start > timeout:
                        raise TimeoutError(f"no result from {self.where} in {timeout:g} s")
                yield self._fetch(future, first)
        finally:
            for future in futures:
                future.release()

    def _fetch(self, future: Any, first: Any) -> Any:
        """A finished task's result, or the one line that says why there is none."""
        distributed: Any = importlib.import_module("distributed")
        killed: type[BaseException] = distributed.KilledWorker
        try:
            return future.result(timeout=FETCH_TIMEOUT)
        except TimeoutError:
            raise self._lost(f"no result in {FETCH_TIMEOUT:g} s") from None
        except killed:
            raise ClusterError(
                f"the work on {_name(first)} took down {ALLOWED_FAILURES} Dask workers in turn",
                hint="the workers run out of memory or crash on it; give them more memory, or "
                "take the input out",
            ) from None
        except ImportError as error:
            raise ClusterError(
                f"the Dask workers of {self.where} cannot run ecssgyro: {error}",
                hint="install ecssgyro (this version) on every worker",
            ) from None
        except _lost_errors() as error:
            raise self._lost(type(error).__name__) from None

    def _check_connected(self) -> None:
        """Raise once the client has been away from its scheduler longer than allowed."""
        status = self.client.status
        if status == "running":
            self._away_since = None
            return
        if self._away_since is None:
            self._away_since = time.monotonic()
        away = time.monotonic() - self._away_since
        if status in ("closing", "closed") or away > self.lost_timeout:
            raise self._lost(status)

    def _lost(self, why: str) -> ClusterError:
        return ClusterError(
            f"lost the Dask scheduler at {self.where} mid-run ({why}); nothing was written",
            hint="restart the scheduler and its workers, then run the command again",
            setting="scheduler",
        )

    def shutdown(self, wait: bool = True, *, cancel_futures: bool = False) -> None:
        """The client is closed by `cluster_executor`, which opened it."""


def _name(argument: Any) -> str:
    """The first argument of a call as a message names it: a task's record path."""
    path = getattr(argument, "path", None)
    return str(path) if path is not None else repr(argument)[:80]


def _worker_version() -> str:
    return __version__


def _lost_errors() -> tuple[type[BaseException], ...]:
    """The errors of a connection lost mid-run, as the client raises them."""
    import asyncio
    from concurrent.futures import CancelledError

    from distributed.comm.core import CommClosedError

    return (CommClosedError, CancelledError, asyncio.CancelledError, ConnectionError)
