"""Independent tasks in local processes or on a Dask cluster, yielded as they complete.

One pool for every parallel computation below the CLI: the sweep's blocks of grid points
(:mod:`proofs_check.sweep`) and the property checks' drawn examples
(:mod:`proofs_check.checks.properties.runner`). The caller puts the results back in order, so the
numbers never depend on how many processes ran them; only the order of completion does.

Local workers are spawned (a fresh interpreter each: no forked copy of the parent's threads or BLAS
state). ``scheduler`` is the address of a running ``dask.distributed`` scheduler (or a
``distributed.Client``); the optional extra ``massera-check[distributed]`` installs it.

An address comes from the command line, so it is checked before dask sees it: dask's own connect
bounds only the TCP connect, not the greeting that follows (a server that accepts and stays silent
holds ``Client()`` for ever), and its TCP comm allocates whatever length the first 8 bytes announce
(a server that answers junk makes it reserve exabytes, or fill gigabytes). So the address must be
``tcp://`` or ``tls://`` host:port (:func:`check_scheduler_address`), and a probe of our own reads
the scheduler's greeting with a deadline and a size limit (:func:`probe_scheduler`) before
``distributed.Client`` connects: a bad address is a one-line error within seconds. This guards
against a wrong address, not a hostile cluster: dask unpickles what a scheduler sends, so the
scheduler must be one the user trusts (over ``tls://`` with a CA, where the network is not).

Sits at the bottom of the import graph beside :mod:`proofs_check.config`: it imports only the errors.
"""

from __future__ import annotations

import ipaddress
import os
import re
import socket
import struct
import threading
import time
from collections.abc import Callable, Iterator, Sequence
from typing import Any

from proofs_check.errors import MasseraCheckError


def default_jobs() -> int:
    """The local CPU count (the processes this one may use, where the OS says)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # pragma: no cover - macOS, Windows
        return max(1, os.cpu_count() or 1)


def completed(fn: Callable[..., Any], tasks: Sequence[tuple[Any, ...]], *, jobs: int = 1, scheduler: Any = None,
              shared: tuple[Any, ...] = ()) -> Iterator[tuple[int, Any]]:
    """``(k, fn(*shared, *tasks[k]))`` for every task, in the order they complete.

    Serial (in this process, in order) when ``jobs <= 1`` or there is one task and no scheduler; in
    a pool of ``jobs`` spawned processes otherwise (kept for later calls); on the Dask cluster ``scheduler`` if one
    is given (``shared`` is then sent once to every worker). ``fn`` and the arguments must pickle:
    a module-level function and plain data.
    """
    if scheduler is not None:
        yield from _on_dask(fn, tasks, scheduler, shared)
        return
    if jobs <= 1 or len(tasks) <= 1:
        for k, task in enumerate(tasks):
            yield k, fn(*shared, *task)
        return
    from concurrent.futures import as_completed
    from concurrent.futures.process import BrokenProcessPool

    ex = _pool(jobs)
    futures = {ex.submit(fn, *shared, *task): k for k, task in enumerate(tasks)}
    try:
        for fut in as_completed(futures):
            yield futures[fut], fut.result()
    except BrokenProcessPool as exc:
        _POOLS.pop(jobs, None)  # the next call starts a new pool
        raise MasseraCheckError(f"--jobs {jobs}: a worker process died or could not start ({exc})",
                                fix="run with --jobs 1, or (calling the library) from a script file whose main "
                                    "part is under `if __name__ == \"__main__\":` (spawned workers re-import it)"
                                ) from None
    finally:
        for fut in futures:  # a caller that stops early (an error) leaves no queued work behind
            fut.cancel()


#: the local pools, one per size, kept for the life of the process: a property check or a sweep
#: then pays the workers' start-up (importing sympy, scipy and the checks, ~2 s) once per run, not
#: once per call; closed at exit
_POOLS: dict[int, Any] = {}


def _pool(jobs: int) -> Any:
    pool = _POOLS.get(jobs)
    if pool is None:
        import atexit
        import multiprocessing
        from concurrent.futures import ProcessPoolExecutor

        pool = ProcessPoolExecutor(max_workers=jobs, mp_context=multiprocessing.get_context("spawn"))
        if not _POOLS:
            atexit.register(shutdown)
        _POOLS[jobs] = pool
    return pool


def shutdown() -> None:
    """Stop the local worker processes (at exit; a caller may do it earlier)."""
    while _POOLS:
        _POOLS.popitem()[1].shutdown(wait=True, cancel_futures=True)


def _on_dask(fn: Callable[..., Any], tasks: Sequence[tuple[Any, ...]], scheduler: Any,
             shared: tuple[Any, ...]) -> Iterator[tuple[int, Any]]:
    _need_distributed()
    from distributed import Client, as_completed

    own = not isinstance(scheduler, Client)
    client = _connect(Client, scheduler) if own else scheduler
    try:
        sent = [client.scatter(s, broadcast=True) for s in shared]
        futures = [client.submit(fn, *sent, *task, pure=False) for task in tasks]
        index = {f.key: k for k, f in enumerate(futures)}
        for fut in as_completed(futures):  # type: ignore[no-untyped-call]  # distributed is untyped
            yield index[fut.key], fut.result()
    finally:
        if own:
            client.close()


def _need_distributed() -> None:
    try:
        import distributed  # noqa: F401
    except ImportError:
        raise MasseraCheckError("--scheduler needs the 'distributed' package",
                                fix="pip install 'massera-check[distributed]'") from None


#: the time to reach a scheduler, from the name lookup to the Client's registration: a running
#: scheduler greets a new connection in milliseconds, so 5 s is room for a slow DNS, a TLS handshake
#: and a loaded machine, and keeps the CLI's promise of a result or an error within 10 s (the
#: Client gets what the probe left of it, at least CLIENT_MIN_SECONDS); dask's own default is 30 s
CONNECT_SECONDS = 5.0

#: the least time left to ``distributed.Client`` after the probe: its own connect, the scheduler's
#: identity and the stream start, each a local round trip once the probe has heard the scheduler
CLIENT_MIN_SECONDS = 1.0

#: the largest greeting the probe reads: a scheduler's is a msgpack map of compression, Python
#: version and pickle protocol (58 bytes from dask 2026.11); 64 KiB is far above any real one and
#: nothing for memory
MAX_GREETING_BYTES = 64 * 1024

#: a host name of letters, digits and '-' per RFC 1123 label; '_' too, since Docker Compose and
#: many internal DNS zones name hosts with it (dask_scheduler) and resolvers accept it
_LABEL = re.compile(r"(?!-)[A-Za-z0-9_-]{1,63}(?<!-)")

_ADDRESS_FIX = "give the address of a running dask scheduler, e.g. tcp://127.0.0.1:8786"


def check_scheduler_address(text: str) -> str:
    """``text`` as ``tcp://host:port`` or ``tls://host:port`` (a bare ``host:port`` is tcp, as dask
    reads it), or a MasseraCheckError naming the rule it breaks.

    Only the form is checked, not that anything answers (:func:`probe_scheduler`): cheap enough for
    argument parsing. The other dask schemes are refused: ``inproc://`` reaches only a scheduler in
    this process (a library caller passes its Client or cluster instead), ``ucx://`` needs ucx-py
    and crashed dask's connector without it, and ``ws://``/``wss://`` frame messages otherwise, so
    the probe could not bound what they send.
    """
    def bad(rule: str) -> MasseraCheckError:
        return MasseraCheckError(f"--scheduler {_shown(text)}: {rule}", fix=_ADDRESS_FIX)

    if not isinstance(text, str):
        raise bad("an address is a text, tcp://host:port")
    if not text.strip():
        raise bad("the address is empty")
    if len(text) > 300:  # 253 for the longest host name, 5 for the port, the scheme and separators
        raise bad("longer than any tcp://host:port")
    if not text.isascii() or not text.isprintable() or any(c.isspace() for c in text):
        raise bad("an address has no spaces, control or non-ASCII characters (an IDN host goes in its xn-- form)")
    scheme, sep, rest = text.partition("://")
    if not sep:
        scheme, rest = "tcp", text
    scheme = scheme.lower()
    if scheme not in ("tcp", "tls"):
        raise bad("only tcp:// and tls:// addresses are supported")
    if any(c in rest for c in "/?#@"):
        raise bad("a scheduler address is host:port, without a path, query, fragment or user name")
    if not rest:
        raise bad("no host and port after the scheme")
    host, colon, port = rest.rpartition(":")
    if not colon:
        raise bad("no port (dask's default must be written out: host:8786)")
    if not (port.isdigit() and 1 <= int(port) <= 65535):
        raise bad(f"the port {port!r} is not a number from 1 to 65535")
    if not host:
        raise bad("no host before the port")
    if ":" in host and not host.startswith("["):
        raise bad("an IPv6 address goes in brackets, e.g. tcp://[::1]:8786")
    if not _valid_host(host):
        raise bad(f"{host!r} is not a host name or an IP address")
    return f"{scheme}://{host}:{int(port)}"


def _valid_host(host: str) -> bool:
    if host.startswith("[") and host.endswith("]"):
        try:
            ipaddress.IPv6Address(host[1:-1])
        except ValueError:
            return False
        return True
    if all(c.isdigit() or c == "." for c in host):  # all digits: an IPv4 address or nothing (no 1.2.3)
        try:
            ipaddress.IPv4Address(host)
        except ValueError:
            return False
        return True
    name = host[:-1] if host.endswith(".") else host  # the root's dot of a fully qualified name
    return len(name) <= 253 and all(_LABEL.fullmatch(label) for label in name.split("."))


def _shown(text: Any) -> str:
    """The value in a message: as typed, quoted when empty or odd, cut when long (one line)."""
    if not isinstance(text, str):
        return repr(text)[:80]
    shown = text if text and text.isascii() and text.isprintable() and " " not in text else repr(text)
    return shown if len(shown) <= 80 else shown[:77] + "..."


def probe_scheduler(address: str, timeout: float | None = None) -> str:
    """``address`` checked (:func:`check_scheduler_address`) and heard: a server there sent a
    greeting in dask's framing within ``timeout`` seconds (default: :data:`CONNECT_SECONDS`, or
    dask's ``distributed.comm.timeouts.connect`` when shorter); a MasseraCheckError otherwise.

    Reads the first message exactly as dask's TCP comm would (an 8-byte length, the frames, the
    buffers they announce), but stops at :data:`MAX_GREETING_BYTES` and at the deadline, so that
    neither a silent server nor one that answers junk can hold or exhaust the Client that follows.
    A connection refused is retried until the deadline (a scheduler may still be starting), as dask
    does. The greeting is decoded as plain msgpack, never with dask's hooks (which would unpickle).
    Closes the connection after the greeting: the scheduler logs that at INFO level, no more.
    """
    text, address = address, check_scheduler_address(address)
    _need_distributed()
    budget = _connect_seconds() if timeout is None else timeout
    _probe(address, time.monotonic() + budget, budget, text)
    return address


def _connect_seconds() -> float:
    try:
        import dask
        from dask.utils import parse_timedelta

        configured = parse_timedelta(dask.config.get("distributed.comm.timeouts.connect"), default="seconds")
    except Exception:  # noqa: BLE001 - no dask, or a setting it cannot read: ours holds
        return CONNECT_SECONDS
    return min(CONNECT_SECONDS, configured) if configured and configured > 0 else CONNECT_SECONDS


class _NoScheduler(Exception):
    """Why a probe failed, in words for the one-line error."""


def _probe(address: str, deadline: float, budget: float, shown: str) -> None:
    scheme, _, location = address.partition("://")
    host, _, port = location.rpartition(":")
    host = host.strip("[]")
    try:
        context = _tls_context() if scheme == "tls" else None
        sock = _open(host, int(port), deadline, budget)
        try:
            if context is not None:
                sock = _tls_handshake(context, sock, host, deadline, budget)
            _read_greeting(sock, deadline, budget)
        finally:
            sock.close()
    except _NoScheduler as why:
        raise MasseraCheckError(f"--scheduler {_shown(shown)}: cannot connect to a Dask scheduler ({why})",
                                fix=_ADDRESS_FIX) from None


def _left(deadline: float) -> float:
    return deadline - time.monotonic()


def _open(host: str, port: int, deadline: float, budget: float) -> socket.socket:
    """A TCP connection to host:port, the name resolved in a thread so that a slow DNS is bounded too
    (getaddrinfo has no timeout of its own); refused connections retried until the deadline."""
    found: list[Any] = []
    lookup = threading.Thread(target=_resolve, args=(host, port, found), daemon=True, name="scheduler-lookup")
    lookup.start()
    lookup.join(max(_left(deadline), 0.0))
    if not found:
        raise _NoScheduler(f"the host name {host!r} did not resolve within {budget:g} s")
    if isinstance(found[0], BaseException):
        raise _NoScheduler(f"the host name {host!r} does not resolve ({_words(found[0])})")
    last: BaseException | None = None
    pause = 0.05
    while _left(deadline) > 0:
        for family, kind, proto, _, where in found[0]:
            sock = socket.socket(family, kind, proto)
            try:
                sock.settimeout(max(_left(deadline), 1e-3))
                sock.connect(where)
                return sock
            except OSError as exc:
                sock.close()
                last = exc
                if isinstance(exc, TimeoutError) or _left(deadline) <= 0:
                    break
        if isinstance(last, TimeoutError):
            break
        time.sleep(max(min(pause, _left(deadline)), 0.0))
        pause = min(pause * 2, 0.5)
    if isinstance(last, ConnectionRefusedError):
        raise _NoScheduler(f"nothing listens on that port (connection refused for {budget:g} s)")
    if last is None or isinstance(last, TimeoutError):
        raise _NoScheduler(f"no answer to the connection within {budget:g} s")
    raise _NoScheduler(_words(last))


def _resolve(host: str, port: int, found: list[Any]) -> None:
    try:
        found.append(socket.getaddrinfo(host, port, type=socket.SOCK_STREAM))
    except Exception as exc:  # noqa: BLE001 - told to the caller, which words it
        found.append(exc)


def _tls_context() -> Any:
    """The client TLS context dask's Client would use (dask's TLS settings), or why there is none."""
    from distributed.security import Security

    try:
        context = Security().get_connection_args("client").get("ssl_context")  # type: ignore[no-untyped-call]
    except Exception as exc:  # noqa: BLE001 - a bad certificate path or file: the user's settings
        raise _NoScheduler(f"dask's TLS settings cannot be used ({_words(exc)})") from None
    if context is None:
        raise _NoScheduler("tls:// needs dask's TLS settings: distributed.comm.tls.ca-file, "
                           "distributed.comm.tls.client.cert and .key")
    return context


def _tls_handshake(context: Any, sock: socket.socket, host: str, deadline: float, budget: float) -> Any:
    try:
        sock.settimeout(max(_left(deadline), 1e-3))
        return context.wrap_socket(sock, server_hostname=host)
    except TimeoutError:
        raise _NoScheduler(f"no TLS handshake within {budget:g} s") from None
    except OSError as exc:  # ssl.SSLError is one
        raise _NoScheduler(f"the TLS handshake failed ({_words(exc)})") from None


def _read_greeting(sock: Any, deadline: float, budget: float) -> None:
    import msgpack
    from distributed.protocol.utils import unpack_frames

    # dask's TCP comm: the length of the frames not sent apart ("Q", native order, as dask packs it),
    # those frames, whose header may announce more buffers sent after them
    (size,) = struct.unpack("Q", _receive(sock, 8, deadline, budget))
    if size > MAX_GREETING_BYTES:
        raise _NoScheduler(f"not a dask scheduler: its first message announces {size} bytes, a "
                           f"scheduler's greeting is a few hundred")
    not_dask = _NoScheduler("not a dask scheduler: its first message is not a dask greeting")
    try:
        frames, missing = unpack_frames(_receive(sock, size, deadline, budget), partial=True)
    except _NoScheduler:
        raise
    except Exception:  # noqa: BLE001 - struct.error, IndexError, ...: junk, whatever the error
        raise not_dask from None
    if size + sum(missing) > MAX_GREETING_BYTES:
        raise _NoScheduler(f"not a dask scheduler: its first message announces {size + sum(missing)} bytes, a "
                           f"scheduler's greeting is a few hundred")
    for n in missing:
        _receive(sock, n, deadline, budget)
    # the greeting is one msgpack map of plain values (compression, Python version, pickle
    # protocol): decoded here without dask's hooks, since dask would log junk at CRITICAL level with
    # a traceback (on the CLI's stderr), and would unpickle a "__Pickled__" entry
    try:
        greeting = msgpack.unpackb(bytes(frames[0]), object_hook=_plain, use_list=False, strict_map_key=False)
    except Exception:  # noqa: BLE001 - ExtraData, FormatError, ValueError, IndexError, ...
        raise not_dask from None
    if not isinstance(greeting, dict):
        raise not_dask


def _plain(obj: dict[str, Any]) -> dict[str, Any]:
    if "__Serialized__" in obj or "__Pickled__" in obj:
        raise ValueError("a serialized object in a greeting")
    return obj


def _receive(sock: Any, n: int, deadline: float, budget: float) -> bytes:
    data = bytearray()
    try:
        while len(data) < n:
            left = _left(deadline)
            if left <= 0:
                raise TimeoutError
            sock.settimeout(left)
            chunk = sock.recv(min(n - len(data), 65536))
            if not chunk:
                raise _NoScheduler("the server closed the connection before a dask greeting")
            data += chunk
    except TimeoutError:
        raise _NoScheduler(f"the server accepted the connection but sent no dask greeting within {budget:g} s"
                           ) from None
    except OSError as exc:
        raise _NoScheduler(f"the connection failed while reading the greeting ({_words(exc)})") from None
    return bytes(data)


def _words(exc: BaseException) -> str:
    """An exception as a short phrase: its type and message, on one line, cut at 200 characters."""
    if isinstance(exc, OSError) and exc.strerror:  # "Name or service not known", not "[Errno -2] ..."
        return exc.strerror
    text = " ".join(str(exc).split()) or "no message"
    text = f"{type(exc).__name__}: {text}"
    return text if len(text) <= 200 else text[:197] + "..."


def _connect(client_class: Any, scheduler: Any) -> Any:
    """A ``distributed.Client`` on ``scheduler``: an address is checked and probed first, then the
    Client gets what is left of the same deadline; whatever it raises while connecting (an OSError,
    a timeout, dask's CommClosedError, a ValueError or MemoryError from a reply that is not dask's)
    is the one-line error."""
    if isinstance(scheduler, str):  # the same steps as probe_scheduler, on one deadline with the Client
        address = check_scheduler_address(scheduler)
        budget = _connect_seconds()
        deadline = time.monotonic() + budget
        _probe(address, deadline, budget, scheduler)
        args: tuple[Any, ...] = (address,)
        kwargs = {"timeout": max(_left(deadline), CLIENT_MIN_SECONDS)}
    else:  # a Cluster object: it knows its own address and how to reach it
        args, kwargs = (scheduler,), {}
    try:
        return client_class(*args, **kwargs)
    except Exception as exc:  # noqa: BLE001 - every way of failing to connect is the user's address
        cause = _words(exc)
        if isinstance(exc, TimeoutError) and not str(exc):  # asyncio's, from a wait_for: no message
            cause = f"it greeted, then did not answer dask's Client within {kwargs.get('timeout', 0):.3g} s"
        raise MasseraCheckError(f"--scheduler {_shown(scheduler)}: cannot connect to a Dask scheduler "
                                f"({cause})", fix=_ADDRESS_FIX) from None
