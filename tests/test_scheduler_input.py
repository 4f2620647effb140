"""--scheduler ADDRESS from a hostile or mistaken user: a one-line error within seconds, never a
traceback, a hang or a process that eats the machine's memory.

The servers below stand in for what a wrong address may reach: a tarpit (accepts, never answers:
dask's handshake has no timeout), a server that answers junk starting with a huge length (dask's
TCP comm allocates it), one that answers a well-framed message that is not dask's, and a closed port.
They bind to 127.0.0.1 only, stop with their fixture, and send a bounded amount.
"""

from __future__ import annotations

import os
import resource
import socket
import struct
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Iterator
from pathlib import Path

import pytest

from proofs_check import parallel
from proofs_check.errors import MasseraCheckError

pytest.importorskip("distributed")

ROOT = Path(__file__).resolve().parents[1]
PARAM_FILE = ROOT / "models" / "ex-linear-param.toml"

#: the bound every failure must meet in these tests: the CLI promises 10 s, the rest is a loaded
#: 2-core machine's slack
BOUND_SECONDS = 15.0

#: the most junk a garbage server sends on one connection: far more than a probe reads, far less
#: than would matter if something did read it
JUNK_LIMIT = 64 * 1024 * 1024


def _square(x: int) -> int:
    return x * x


class _Server:
    """A listening socket on 127.0.0.1 whose every connection gets ``answer(conn, stop)``, in daemon
    threads; ``close()`` stops accepting and closes every connection."""

    def __init__(self, answer: Callable[[socket.socket, threading.Event], None]) -> None:
        self.stop = threading.Event()
        self._answer = answer
        self._conns: list[socket.socket] = []
        self._sock = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        self._sock.bind(("127.0.0.1", 0))
        self._sock.listen(16)
        self._sock.settimeout(0.1)
        self.port = self._sock.getsockname()[1]
        self.address = f"tcp://127.0.0.1:{self.port}"
        self._thread = threading.Thread(target=self._accept, daemon=True, name="test-server")
        self._thread.start()

    def _accept(self) -> None:
        deadline = time.monotonic() + 300  # a test that forgets to close still ends its server
        while not self.stop.is_set() and time.monotonic() < deadline:
            try:
                conn, _ = self._sock.accept()
            except (TimeoutError, OSError):
                continue
            self._conns.append(conn)
            threading.Thread(target=self._answer, args=(conn, self.stop), daemon=True).start()
        self._sock.close()

    def close(self) -> None:
        self.stop.set()
        self._thread.join(5)
        for conn in self._conns:
            conn.close()


def _silent(conn: socket.socket, stop: threading.Event) -> None:
    stop.wait(120)


def _junk(conn: socket.socket, stop: threading.Event) -> None:
    """A length of 2**62, then random bytes, to at most JUNK_LIMIT."""
    conn.settimeout(5)
    try:
        conn.sendall(struct.pack("Q", 2**62))
        sent, block = 0, os.urandom(65536)
        while sent < JUNK_LIMIT and not stop.is_set():
            conn.sendall(block)
            sent += len(block)
    except OSError:
        pass


def _framed(payload: bytes) -> bytes:
    """``payload`` as the one frame of a first message in dask's TCP framing."""
    from distributed.protocol.utils import pack_frames

    body = pack_frames([payload])
    return struct.pack("Q", len(body)) + body


def _greeting_then_silence(payload: bytes) -> Callable[[socket.socket, threading.Event], None]:
    def answer(conn: socket.socket, stop: threading.Event) -> None:
        try:
            conn.sendall(_framed(payload))
        except OSError:
            return
        stop.wait(120)

    return answer


#: a greeting as a scheduler of this dask version sends it, as far as its keys go
DASK_LIKE = {"compression": None, "python": tuple(sys.version_info[:3]), "pickle-protocol": 5}


@pytest.fixture
def server() -> Iterator[Callable[[Callable[[socket.socket, threading.Event], None]], _Server]]:
    started: list[_Server] = []

    def start(answer: Callable[[socket.socket, threading.Event], None]) -> _Server:
        started.append(_Server(answer))
        return started[-1]

    yield start
    for s in started:
        s.close()


@pytest.fixture
def closed_port() -> str:
    sock = socket.socket()
    sock.bind(("127.0.0.1", 0))
    port = sock.getsockname()[1]
    sock.close()  # nothing listens there now (bound, never listened: no TIME_WAIT either)
    return f"tcp://127.0.0.1:{port}"


def _fails(scheduler: str) -> tuple[str, float]:
    """completed() on ``scheduler``: the MasseraCheckError's one line and the seconds it took."""
    start = time.monotonic()
    with pytest.raises(MasseraCheckError) as caught:
        list(parallel.completed(_square, [(1,), (2,)], scheduler=scheduler))
    return caught.value.one_line(), time.monotonic() - start


BAD_FORMS = [
    ("ucx://x:1", "only tcp:// and tls:// addresses are supported"),
    ("inproc://192.0.2.2/1/1", "only tcp:// and tls:// addresses are supported"),
    ("ws://127.0.0.1:8786", "only tcp:// and tls:// addresses are supported"),
    ("", "the address is empty"),
    ("tcp://", "no host and port"),
    ("tcp://host:99999", "not a number from 1 to 65535"),
    ("tcp://host:0", "not a number from 1 to 65535"),
    ("tcp://a b:1", "no spaces"),
    ("tcp://x:1/path", "without a path"),
    ("tcp://x:1?timeout=1", "without a path, query"),
    ("/tmp/dask.sock", "without a path"),
    ("tcp://host", "no port"),
    ("tcp://999.1.1.1:8786", "not a host name or an IP address"),
    ("tcp://-bad-:8786", "not a host name or an IP address"),
    ("::1:8786", "IPv6 address goes in brackets"),
    ("x" * 5000, "longer than any"),
]


@pytest.mark.parametrize(("text", "rule"), BAD_FORMS)
def test_a_bad_address_is_refused_before_any_connection(text: str, rule: str) -> None:
    with pytest.raises(MasseraCheckError) as caught:
        parallel.check_scheduler_address(text)
    line = caught.value.one_line()
    assert rule in line and "tcp://127.0.0.1:8786" in caught.value.fix
    assert line.startswith("--scheduler ") and (text[:40] in line or repr(text)[:40] in line)  # the value
    assert len(line) < 400
    message, elapsed = _fails(text)  # the same rule inside completed(), for a library caller
    assert rule in message and elapsed < 1


@pytest.mark.parametrize(("text", "address"), [
    ("127.0.0.1:8786", "tcp://127.0.0.1:8786"),
    ("tcp://localhost:8786", "tcp://localhost:8786"),
    ("TLS://scheduler.example.org:8786", "tls://scheduler.example.org:8786"),
    ("tcp://dask_scheduler:8786", "tcp://dask_scheduler:8786"),
    ("tcp://[::1]:8786", "tcp://[::1]:8786"),
])
def test_a_good_address_is_given_back_with_its_scheme(text: str, address: str) -> None:
    from distributed.comm.addressing import parse_address

    assert parallel.check_scheduler_address(text) == address
    assert parse_address(address)[0] == address[:3]


def test_dask_reads_a_bare_host_and_port_as_tcp() -> None:
    from distributed.comm.addressing import parse_address

    assert parse_address("127.0.0.1:8786") == ("tcp", "127.0.0.1:8786")


def test_a_tarpit_is_an_error_within_the_connect_time(server) -> None:
    tarpit = server(_silent)
    start = time.monotonic()
    with pytest.raises(MasseraCheckError, match="sent no dask greeting within 5 s"):
        parallel.probe_scheduler(tarpit.address)
    elapsed = time.monotonic() - start
    assert parallel.CONNECT_SECONDS - 0.5 < elapsed < parallel.CONNECT_SECONDS + 2


def test_a_tarpit_through_completed_honours_a_shorter_dask_setting(server) -> None:
    import dask

    tarpit = server(_silent)
    with dask.config.set({"distributed.comm.timeouts.connect": "1s"}):
        message, elapsed = _fails(tarpit.address)
    assert f"--scheduler {tarpit.address}: cannot connect to a Dask scheduler" in message
    assert "no dask greeting within 1 s" in message and elapsed < 3


def test_a_server_answering_a_huge_length_is_refused_at_once(server) -> None:
    garbage = server(_junk)
    message, elapsed = _fails(garbage.address)
    assert f"announces {2**62} bytes" in message and "not a dask scheduler" in message
    assert elapsed < 2


@pytest.mark.parametrize("payload", [b"\xc1\xc1\xc1\xc1", b"\x2a", b"\x81\xab__Pickled__\x01"],
                         ids=["not-msgpack", "not-a-map", "a-pickle"])
def test_a_well_framed_reply_that_is_not_a_greeting_is_refused_by_the_probe(server, payload: bytes) -> None:
    """Junk in dask's framing: dask would log it at CRITICAL level with a traceback (or unpickle it)."""
    nonsense = server(_greeting_then_silence(payload))
    message, elapsed = _fails(nonsense.address)
    assert "its first message is not a dask greeting" in message and elapsed < 2


@pytest.mark.parametrize(("greeting", "cause"), [({}, "ValueError: Your Dask versions may not be in sync"),
                                                 (DASK_LIKE, "it greeted, then did not answer")],
                         ids=["empty", "dask-like"])
def test_a_greeting_then_silence_is_the_clients_error_in_one_line(server, greeting: dict, cause: str) -> None:
    """The probe hears a greeting; dask's Client then fails (a missing key, or no answer to its
    identity request) and whatever it raises is the one-line error, within the bound."""
    import msgpack

    mute = server(_greeting_then_silence(msgpack.packb(greeting)))
    message, elapsed = _fails(mute.address)
    assert message.startswith(f"--scheduler {mute.address}: cannot connect to a Dask scheduler ({cause}")
    assert elapsed < parallel.CONNECT_SECONDS + 2


def test_a_closed_port_is_retried_until_the_connect_time(closed_port: str) -> None:
    start = time.monotonic()
    with pytest.raises(MasseraCheckError, match="connection refused for 5 s"):
        parallel.probe_scheduler(closed_port)
    assert time.monotonic() - start < parallel.CONNECT_SECONDS + 2


def test_a_name_that_does_not_resolve_is_a_one_line_error() -> None:
    # .invalid never resolves (RFC 2606); offline the lookup fails as fast
    message, elapsed = _fails("tcp://no-such-host.invalid:8786")
    assert "does not resolve" in message or "did not resolve" in message
    assert elapsed < BOUND_SECONDS


def test_tls_without_dask_tls_settings_says_which_settings() -> None:
    message, elapsed = _fails("tls://127.0.0.1:8786")
    assert "distributed.comm.tls.ca-file" in message and elapsed < 2


def test_a_real_scheduler_passes_the_probe() -> None:
    import distributed

    with distributed.LocalCluster(processes=False, n_workers=1, threads_per_worker=1, protocol="tcp",
                                  dashboard_address=None) as cluster:
        assert parallel.probe_scheduler(cluster.scheduler_address) == cluster.scheduler_address
        assert sorted(parallel.completed(_square, [(2,), (3,)], scheduler=cluster.scheduler_address)) == [
            (0, 4), (1, 9)]


def _cli(args: list[str], **kwargs) -> tuple[subprocess.CompletedProcess, float]:
    start = time.monotonic()
    done = subprocess.run([sys.executable, "-m", "verify", *args], capture_output=True, text=True, timeout=60,
                          cwd=ROOT, **kwargs)
    return done, time.monotonic() - start


def _one_line_error(done: subprocess.CompletedProcess) -> str:
    assert done.returncode == 2, done.stderr
    assert "Traceback" not in done.stderr
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("verify: error: --scheduler "), done.stderr
    return lines[0]


def test_the_cli_refuses_a_ucx_address() -> None:
    done, _ = _cli(["claims", "lemma:stiff_dissip", "--quiet", "--scheduler", "ucx://x:1"])
    assert "only tcp:// and tls:// addresses are supported" in _one_line_error(done)


def test_the_cli_ends_on_a_tarpit_within_the_bound(server) -> None:
    tarpit = server(_silent)
    done, elapsed = _cli(["sweep", str(PARAM_FILE), "--param", "A=0:1:2", "--scheduler", tarpit.address])
    assert "sent no dask greeting within 5 s" in _one_line_error(done)
    assert elapsed < BOUND_SECONDS


def _limit_memory() -> None:
    limit = 3 * 1024**3
    resource.setrlimit(resource.RLIMIT_AS, (limit, limit))


def test_the_cli_on_a_garbage_server_stays_within_3_gb(server) -> None:
    garbage = server(_junk)
    done, elapsed = _cli(["sweep", str(PARAM_FILE), "--param", "A=0:1:2", "--scheduler", garbage.address],
                         preexec_fn=_limit_memory)
    assert "not a dask scheduler" in _one_line_error(done)
    assert elapsed < BOUND_SECONDS
