"""A fork server for the workflow's local jobs (issue 44): each job still in a process of its own, without
paying for Python's imports and numba's kernel loads again.

Every rule script run by Snakemake is a fresh interpreter that imports numpy, scipy, h5py and the package and
loads the compiled kernels it calls from numba's cache: about 1 s of a job's start, 6.5–7 s of a design
sample's five jobs (BENCHMARKS.md, ``bench/job_processes.py``). ``make run`` (:mod:`wpfts.launch`) starts this
server beside Snakemake: it imports what the rule scripts import, loads every kernel numba has cached for
this machine, and listens on a Unix socket named by :data:`ENV`. A rule script's first import
(``scripts/_helpers.py``) then hands its job to the server (:func:`delegate`) before its own imports run: the
server forks a child, which takes the job's standard streams, working directory, environment and arguments
and runs the script Snakemake wrote, as Snakemake would have run it; the job's process waits for the child
and exits with its code. A stop request (SIGTERM, SIGHUP) to the job's process is passed on to the child (a
wear loop stops at its next step boundary, its checkpoint kept); a job's process killed outright takes its
child with it (the server sends it SIGTERM).

The job runs as before wherever there is no server: a SLURM job (``SLURM_JOB_ID``), a job run by hand, a
Snakemake called directly, ``WPFTS_FORK_SERVER=off``, a server that cannot be reached, or a job whose
environment differs from the server's in what is read at import (:data:`IMPORT_ENV`: threads of the linear
algebra libraries, numba's and Python's settings): the server then declines and says why in its log.

What a forked child shares with the server and a fresh process would not: the modules imported (the same
files, imported once), the kernels loaded from numba's cache (the same machine code a fresh process would
load for the same argument types), the string hash seed (``PYTHONHASHSEED``: results never depend on it) and
numpy's global random state (the package never draws from it: every random draw has its seed). The server
is single-threaded (no fork of a process with threads running).
"""

from __future__ import annotations

import json
import os
import signal
import socket
import struct
import sys
import time

#: the environment variable naming the server's socket (set by :mod:`wpfts.launch`; ``off`` disables it)
ENV = "WPFTS_FORK_SERVER"
#: the boot-time clock (s) at which the job's own process started, for its log's "process start" figure
STARTED_ENV = "WPFTS_JOB_STARTED"
#: the thread counts Snakemake sets for a job of one thread (``snakemake.shell``), which the server imports with
THREAD_VARS = (
    "OMP_NUM_THREADS",
    "GOTO_NUM_THREADS",
    "OPENBLAS_NUM_THREADS",
    "MKL_NUM_THREADS",
    "VECLIB_MAXIMUM_THREADS",
    "NUMEXPR_NUM_THREADS",
)
#: environment variables (names or prefixes ending in ``_``) read when the modules are imported: a job whose
#: values differ from the server's runs in its own process
IMPORT_ENV = (*THREAD_VARS, "NUMBA_", "PYTHON", "WPFTS_NUMBA_CACHE", "XDG_CACHE_HOME", "HOME", "MPLBACKEND", "LD_")
#: what the preamble Snakemake writes above every script imports (its ``snakemake`` object unpickled)
PREAMBLE_IMPORTS = ("snakemake.io", "snakemake.logging", "snakemake.iocontainers")
#: a request's header: the length of the JSON that follows
_LENGTH = struct.Struct("!I")


def started_boottime() -> float:
    """The boot-time clock (s) at which this process started (Linux ``/proc/self/stat``, field 22)."""
    with open("/proc/self/stat") as f:
        ticks = int(f.read().rsplit(")", 1)[1].split()[19])
    return ticks / os.sysconf("SC_CLK_TCK")


def _send(sock: socket.socket, doc: dict) -> None:
    data = json.dumps(doc).encode()
    sock.sendall(_LENGTH.pack(len(data)) + data)


def _receive(sock: socket.socket) -> dict | None:
    """The next message, or None when the other end closed the connection."""
    head = _exactly(sock, _LENGTH.size)
    if head is None:
        return None
    body = _exactly(sock, _LENGTH.unpack(head)[0])
    return None if body is None else json.loads(body)


def _exactly(sock: socket.socket, n: int) -> bytes | None:
    chunks, got = [], 0
    while got < n:
        chunk = sock.recv(n - got)
        if not chunk:
            return None
        chunks.append(chunk)
        got += len(chunk)
    return b"".join(chunks)


# -- the job's side ------------------------------------------------------------------------------------------


def delegate() -> int | None:
    """Hand this process's job (a rule script Snakemake started) to the fork server and wait for it: the
    job's exit code, or None when there is no server to take it (the job then runs here, as without one)."""
    path = os.environ.get(ENV, "")
    if not path or path == "off" or "SLURM_JOB_ID" in os.environ:
        return None
    try:
        started = started_boottime()
        sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        sock.connect(path)
    except (OSError, ValueError, IndexError, AttributeError):  # no server, or not Linux
        return None
    with sock:
        request = {"argv": sys.argv, "cwd": os.getcwd(), "env": dict(os.environ), "path": sys.path, "started": started}
        socket.send_fds(sock, [b"j"], [0, 1, 2])
        _send(sock, request)
        answer = _receive(sock)
        if answer is None or "pid" not in answer:
            return None  # declined (the server's log says why) or gone: run here
        child = answer["pid"]

        def forward(signum, frame):
            try:
                os.kill(child, signum)
            except ProcessLookupError:
                pass

        for s in (signal.SIGTERM, signal.SIGHUP):
            signal.signal(s, forward)
        # Ctrl-C reaches the child from the terminal (it is in the run's process group): passed on as well, it
        # would be a second stop request, which ends a wear loop inside its step instead of at its end
        signal.signal(signal.SIGINT, signal.SIG_IGN)
        done = _receive(sock)
    if done is None:
        print(f"wpfts: the fork server ended while it ran this job (its child {child})", file=sys.stderr)
        return 1
    return int(done["exit"])


# -- the server's side ---------------------------------------------------------------------------------------


def import_differences(env: dict, own: dict | None = None) -> list[str]:
    """The variables of :data:`IMPORT_ENV` whose values differ between ``env`` and ``own`` (this process's)."""
    own = dict(os.environ) if own is None else own
    keys = {k for k in (*env, *own) if k.startswith(IMPORT_ENV) and k != ENV}
    return sorted(k for k in keys if env.get(k) != own.get(k))


def run_script(argv: list[str]) -> int:
    """Run ``argv[0]`` as ``__main__`` (as ``python argv[0] argv[1:]`` would), its exit code; at its end what
    the interpreter's exit would do (atexit handlers, logging's flush, the standard streams flushed)."""
    import runpy
    import traceback

    sys.argv = list(argv)
    try:
        runpy.run_path(argv[0], run_name="__main__")
        code = 0
    except SystemExit as e:
        code = e.code if isinstance(e.code, int) else (0 if e.code is None else 1)
        if not isinstance(e.code, int | None):
            print(e.code, file=sys.stderr)
    except KeyboardInterrupt:
        traceback.print_exc()
        code = 128 + signal.SIGINT
    except BaseException:
        traceback.print_exc()
        code = 1
    import atexit
    import logging

    atexit._run_exitfuncs()
    logging.shutdown()
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (OSError, ValueError):
            pass
    return code


class Server:
    """The listening socket, the children running jobs (pid → the job's connection), the log."""

    def __init__(self, path: str, log):
        self.path, self.log = path, log
        self.children: dict[int, socket.socket] = {}
        self.listener = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        self.listener.bind(path)
        self.listener.listen(64)
        self.wake_r, self.wake_w = os.pipe()
        os.set_blocking(self.wake_w, False)
        self.gone: set[socket.socket] = set()  # connections of jobs killed while their child runs
        self.kernels: CachedKernels | None = None  # set by the warm-up
        self.stopping = False

    def say(self, message: str) -> None:
        print(f"{time.strftime('%H:%M:%S')} {message}", file=self.log, flush=True)

    def take(self, conn: socket.socket) -> None:
        """Read one job's request and fork its child, or decline it."""
        conn.settimeout(10.0)
        fds, pid = [], None
        try:
            _, fds, _, _ = socket.recv_fds(conn, 1, 3)
            request = _receive(conn)
            differ = import_differences(request["env"]) if request else ["(no request)"]
            if differ or len(fds) != 3:
                self.say(f"declined {request and request['argv'][0]}: differs in {', '.join(differ) or 'its streams'}")
                _send(conn, {"declined": differ})
                conn.close()
                return
            for stream in (sys.stdout, sys.stderr, self.log):  # nothing buffered for the child to write again
                stream.flush()
            pid = os.fork()
            if pid == 0:
                self._child(request, fds, conn)  # never returns
            _send(conn, {"pid": pid})
            conn.settimeout(None)
            self.children[pid] = conn
            self.say(f"job {os.path.basename(request['argv'][0])}: child {pid}")
        except OSError as e:
            self.say(f"a job's request failed: {e}")
            conn.close()
            if pid is not None and pid not in self.children:  # forked, but its job's process is gone
                os.kill(pid, signal.SIGTERM)
        finally:
            for fd in fds:
                os.close(fd)

    def _child(self, request: dict, fds: list[int], conn: socket.socket):
        code = 1
        try:
            for s in (signal.SIGTERM, signal.SIGHUP, signal.SIGCHLD):
                signal.signal(s, signal.SIG_DFL)
            signal.signal(signal.SIGINT, signal.default_int_handler)
            signal.set_wakeup_fd(-1)
            for c in (self.listener, conn, *self.children.values()):
                c.close()
            for fd in (self.wake_r, self.wake_w):
                os.close(fd)
            for i, fd in enumerate(fds):
                os.dup2(fd, i)
            for fd in fds:
                if fd > 2:
                    os.close(fd)
            os.chdir(request["cwd"])
            os.environ.clear()
            os.environ.update({k: v for k, v in request["env"].items() if k != ENV})
            os.environ[STARTED_ENV] = repr(request["started"])
            sys.path[:] = request["path"]
            import tempfile

            tempfile.tempdir = None  # the job's TMPDIR (Snakemake's tmpdir resource), not the server's
            code = run_script(request["argv"])
        finally:
            os._exit(code)

    def reap(self) -> None:
        """Tell each finished child's job its exit code."""
        while self.children:
            try:
                pid, status = os.waitpid(-1, os.WNOHANG)
            except ChildProcessError:
                return
            if pid == 0:
                return
            code = os.waitstatus_to_exitcode(status)
            conn = self.children.pop(pid, None)
            self.gone.discard(conn)
            if conn is not None:
                try:
                    _send(conn, {"exit": code if code >= 0 else 128 - code})
                except OSError:
                    pass
                conn.close()

    def abandoned(self, conn: socket.socket) -> None:
        """A job's process closed its connection before its child ended (killed): stop the child."""
        self.gone.add(conn)
        for pid, c in self.children.items():
            if c is conn:
                self.say(f"child {pid}: its job's process is gone, sending SIGTERM")
                try:
                    os.kill(pid, signal.SIGTERM)
                except ProcessLookupError:
                    pass

    def serve(self, parent: int) -> None:
        """Take jobs until asked to stop (SIGTERM) or until the launcher ``parent`` is gone."""
        import select

        signal.set_wakeup_fd(self.wake_w)
        while not self.stopping and os.getppid() == parent:
            jobs = [c for c in self.children.values() if c not in self.gone]
            ready, _, _ = select.select([self.listener, self.wake_r, *jobs], [], [], 1.0)
            for r in ready:
                if r is self.listener:
                    self.take(self.listener.accept()[0])
                elif r == self.wake_r:
                    os.read(self.wake_r, 512)
                elif not r.recv(1):
                    self.abandoned(r)
            self.reap()
            if self.kernels is not None and (n := self.kernels.load_new(self.say)):
                self.say(f"loaded {n} more kernels (cached by the jobs meanwhile)")
        self.close()

    def close(self) -> None:
        for pid in self.children:
            try:
                os.kill(pid, signal.SIGTERM)
            except ProcessLookupError:
                pass
        deadline = time.monotonic() + 30.0
        while self.children and time.monotonic() < deadline:
            self.reap()
            time.sleep(0.05)
        self.listener.close()
        try:
            os.unlink(self.path)
        except FileNotFoundError:
            pass


# -- warming up: the imports and the kernels ------------------------------------------------------------------


def script_imports(scripts: str) -> list[str]:
    """The modules the rule scripts in ``scripts`` import (at their top or inside a function), but for the
    scripts' own helpers (``_helpers``: importing it is what hands a job over)."""
    import ast
    from pathlib import Path

    own = {p.stem for p in Path(scripts).glob("*.py")}
    names = set()
    for p in sorted(Path(scripts).glob("*.py")):
        for node in ast.walk(ast.parse(p.read_text(), str(p))):
            if isinstance(node, ast.Import):
                names.update(a.name for a in node.names)
            elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
                names.add(node.module)
    return sorted(n for n in names if n.split(".")[0] not in own)


def _dispatchers():
    """Every numba dispatcher with an on-disk cache among the package's imported modules."""
    import importlib

    # by importlib: this module compiles nothing, and a plain import of numba would put it in the key of the
    # kernels' cache directory (wpfts._numba_cache), so that an edit here would recompile every kernel
    Dispatcher = importlib.import_module("numba.core.dispatcher").Dispatcher

    seen = set()
    for name, module in list(sys.modules.items()):
        if not name.startswith("wpfts") or module is None:
            continue
        for obj in list(vars(module).values()):
            if isinstance(obj, Dispatcher) and id(obj) not in seen and hasattr(obj._cache, "_cache_file"):
                seen.add(id(obj))
                yield obj


class CachedKernels:
    """The package's numba dispatchers with an on-disk cache (found once, after the warm-up's imports: a job's
    own imports happen in its child) and the modification times of their cache indexes when last read."""

    def __init__(self):
        self.dispatchers = list(_dispatchers())
        self.stamps: dict[str, int] = {}
        self.failed = False

    def load_new(self, say) -> int:
        """Load into this process every kernel numba has cached for this machine that is not loaded yet (the
        overloads of each cache index whose file changed since the last call); the number loaded. Nothing is
        compiled: a signature the cache does not hold (or holds for another CPU) is left for the job that
        needs it, which compiles it as a fresh process would. numba's cache internals (0.68): a newer numba
        that moved them only makes the warm-up load nothing (said once in the log)."""
        if self.failed:
            return 0
        import importlib

        loaded = 0
        try:
            lock = importlib.import_module("numba.core.compiler_lock").global_compiler_lock
            for disp in self.dispatchers:
                index = disp._cache._cache_file
                try:
                    stamp = os.stat(index._index_path).st_mtime_ns
                except FileNotFoundError:
                    continue
                if self.stamps.get(index._index_path) == stamp:
                    continue
                self.stamps[index._index_path] = stamp
                magic = disp.targetctx.codegen().magic_tuple()
                for key in index._load_index():
                    if key[1] == magic and tuple(key[0]) not in disp.overloads:
                        with lock:
                            loaded += _load_overload(disp, key[0])
        except Exception as e:  # noqa: BLE001 - a warm-up that fails leaves the jobs to load their kernels
            say(f"loading numba's cached kernels failed ({type(e).__name__}: {e}); the jobs load their own")
            self.failed = True
        return loaded


def _load_overload(disp, sig) -> int:
    """Add the cached overload ``sig`` to ``disp`` as its ``compile`` does on a cache hit; 1, or 0 if the
    cache does not give it."""
    cres = disp._cache.load_overload(sig, disp.targetctx)
    if cres is None:
        return 0
    if not cres.objectmode:
        disp.targetctx.insert_user_function(cres.entry_point, cres.fndesc, [cres.library])
    disp.add_overload(cres)
    return 1


def warm_up(scripts: str, say) -> CachedKernels:
    """Import what Snakemake's preamble and the rule scripts import, then load the cached kernels."""
    import importlib

    t0 = time.perf_counter()
    modules = [*PREAMBLE_IMPORTS, *script_imports(scripts)]
    for name in modules:
        try:
            importlib.import_module(name)
        except Exception as e:  # noqa: BLE001 - the job that imports it says what is wrong
            say(f"import {name} failed ({type(e).__name__}: {e}); left to the jobs")
    t1 = time.perf_counter()
    kernels = CachedKernels()
    n = kernels.load_new(say)
    t2 = time.perf_counter()
    say(f"warm: {len(modules)} modules imported in {t1 - t0:.2f} s, {n} kernels loaded in {t2 - t1:.2f} s")
    return kernels


def main(argv: list[str] | None = None) -> int:
    """``python -m wpfts.forkserver SOCKET SCRIPTS_DIR``: serve the jobs of the launcher that started it."""
    socket_path, scripts = sys.argv[1:] if argv is None else argv
    parent = os.getppid()
    server = Server(socket_path, sys.stdout)

    def stop(signum, frame):
        server.stopping = True

    signal.signal(signal.SIGTERM, stop)
    signal.signal(signal.SIGHUP, stop)
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C reaches the jobs; the launcher stops the server after
    signal.signal(signal.SIGCHLD, lambda signum, frame: None)  # wakes the loop (its wake-up fd) to reap a child
    server.say(f"listening on {socket_path} (pid {os.getpid()})")
    server.kernels = warm_up(scripts, server.say)
    server.serve(parent)
    server.say("stopped")
    return 0


if __name__ == "__main__":
    sys.exit(main())
