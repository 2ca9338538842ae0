"""`tailboom sweep` on a Dask cluster: each task runs a chunk of cases through the tailboom binary.

    pip install "dask[distributed]" numpy
    python examples/python/dask_sweep.py (--cases FILE | --grid NAME=SPEC ... |
            --sample N --dist NAME=normal(MEAN,SD) --dist NAME=uniform(LO,HI) [--lhs] [--seed S])
        [--out DIR] [--scheduler tcp://host:8786] [--workers 2] [--chunk N]
        [--binary target/release/tailboom] [--fmu target/fmu/TailBoom.fmu]
        [any other option of `tailboom sweep`: --duration 2, --step S, --variant 4, --set NAME=V, --peak OUT, ...]

Without --scheduler it starts a LocalCluster of --workers processes. With one,
the workers need neither this project nor a shared file system: the client
sends them the tailboom binary and the FMU once (a worker plugin; each worker
keeps them in its temp dir, by content hash, for the next sweep too). The
workers need the client's OS and C library, as the binary does.

Each task is a chunk of cases (CSV text) for `tailboom sweep --serve`, one
process per worker thread that opens the FMU once and runs chunk after
chunk: the code of `tailboom sweep` and its metrics (the tailboom-analysis
crate), so the rows are `tailboom sweep`'s, to the bit. The cases come from
the same binary (`--cases-out`), so --grid and --sample draw the same cases.

Rows stream to disk as chunks finish (DIR/sweep.parts/, one file per chunk,
written whole), and at the end become DIR/sweep.csv in case order. A worker
that dies mid-chunk loses nothing: the scheduler runs its chunk elsewhere and
the chunk's rows are written once, when its result arrives. Run it again with
the same --out and it resumes: cases already in sweep.csv or sweep.parts/ are
skipped, as `tailboom sweep` skips them. Chunk sizes follow the measured work
per case and cost per task: at most 4 % overhead per chunk, and smaller
chunks towards the end so that the workers finish together. The client holds
no per-case Python objects: cases stream from a file, and a resume keeps 20
bytes per finished case.
"""
import argparse
import array
import csv
import hashlib
import math
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import time

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]
OVERHEAD_MOST = 0.04  # of a chunk's work, its fixed cost at most (under the 5 % asked for) ...
OVERHEAD_LEAST = 0.01  # ... and at least: larger chunks gain nothing and balance worse
DASK_TASK_COST = 0.008  # s per task: the CPU the scheduler and the worker spend on it, measured on a 2-core VM
FIRST_CHUNK = 32  # cases per task before any has been measured
PARTS = "sweep.parts"


# ---- on the workers ----

def cache_dir():
    return pathlib.Path(tempfile.gettempdir()) / "tailboom-dask"


def cached(digest, name, data=None):
    """The path of a payload file on this machine; written (atomically) from `data` if missing."""
    path = cache_dir() / digest[:32] / name
    if not path.exists():
        if data is None:
            raise RuntimeError(f"{name} {digest[:12]} is not on this worker: was the TailBoom plugin registered?")
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(f".{name}.{os.getpid()}")
        tmp.write_bytes(data)
        tmp.chmod(0o755)
        os.replace(tmp, path)
    return str(path)


try:
    from distributed.diagnostics.plugin import WorkerPlugin
except ImportError:  # the module is importable without Dask, e.g. for its helpers
    WorkerPlugin = object


class Engine(WorkerPlugin):
    """TailBoom's engine on a worker: the tailboom binary and the FMU, sent to every worker (those that join
    later too), and the `tailboom sweep --serve` processes that run its tasks' chunks, one per Dask thread
    and kept between tasks (the FMU is opened once, not once per task)."""

    def __init__(self, files, run_args, jobs):
        self.files, self.run_args, self.jobs = files, list(run_args), jobs  # files: [(sha256, name, bytes)]
        what = [d for d, _, _ in files] + self.run_args + [str(jobs)]
        self.name = "tailboom-" + hashlib.sha256("\x1f".join(what).encode()).hexdigest()[:16]

    def setup(self, worker=None):
        import threading
        self.exe, self.fmu = [cached(d, n, data) for d, n, data in self.files]
        self.files = None  # on disk now
        self.idle, self.lock = [], threading.Lock()

    def teardown(self, worker=None):
        with self.lock:
            idle, self.idle = self.idle, []
        for p in idle:
            p.stdin.close()
            try:
                p.wait(timeout=10)
            except subprocess.TimeoutExpired:
                p.kill()

    def start(self):
        cmd = [self.exe, "sweep", "--serve", "--fmu", self.fmu, "--jobs", str(self.jobs), *self.run_args]
        # Dask's nanny sets MALLOC_TRIM_THRESHOLD_=65536 for its Python workers; glibc then hands memory back
        # after every case, and tailboom runs 15-20 % slower. tailboom gets the default.
        env = {k: v for k, v in os.environ.items() if k != "MALLOC_TRIM_THRESHOLD_"}
        return subprocess.Popen(cmd, stdin=subprocess.PIPE, stdout=subprocess.PIPE, env=env,
                                stderr=tempfile.TemporaryFile(), cwd=tempfile.gettempdir())

    def run(self, cases_text):
        """(rows as CSV text with the header, cases, failed, s of the cases' work, s of tailboom's wall
        time, whether this chunk started a tailboom process) of one chunk."""
        with self.lock:
            p = self.idle.pop() if self.idle else None
        fresh = p is None or p.poll() is not None
        p = self.start() if fresh else p
        try:
            data = cases_text.encode()
            p.stdin.write(b"chunk %d\n" % len(data))
            p.stdin.write(data)
            p.stdin.flush()
            head = p.stdout.readline().split()
            body = p.stdout.read(int(head[1])) if len(head) > 1 else b""
        except (OSError, ValueError):
            head = []
        if not head:  # it died: say why
            p.kill()
            p.wait()
            p.stderr.seek(0)
            said = p.stderr.read().decode(errors="replace").strip()
            raise RuntimeError(f"tailboom sweep --serve ended ({p.returncode}): {said}")
        with self.lock:
            self.idle.append(p)
        if head[0] == b"error":
            raise ValueError(f"tailboom sweep refused a chunk: {body.decode()}")
        return body.decode(), int(head[2]), int(head[3]), float(head[4]), float(head[5]), fresh


def run_chunk(engine, cases_text):
    """One task: a chunk of cases (CSV text with its header) through the worker's engine.
    Returns (rows as CSV text with the header, cases, failed, s of the cases' work, s of tailboom's wall
    time, whether it started a tailboom process, s of the task)."""
    from distributed import get_worker
    started = time.perf_counter()
    rows, n, failed, work, wall, fresh = get_worker().plugins[engine].run(cases_text)
    return rows, n, failed, work, wall, fresh, time.perf_counter() - started


# ---- on the client ----

def key(values):
    """A case's 64-bit fingerprint: its values, as text."""
    return int.from_bytes(hashlib.blake2b("\x1f".join(values).encode(), digest_size=8).digest(), "little")


def record_lines(path):
    """(byte offset, line) of each whole record after the header; a last line cut short by a kill is left out."""
    with open(path, "rb") as f:
        f.readline()
        while True:
            at = f.tell()
            line = f.readline()
            if not line.endswith(b"\n"):
                return
            yield at, line


def header_of(path):
    with open(path, newline="") as f:
        return next(csv.reader(f), None)


class Done:
    """The rows already written: (fingerprint of the case, file, byte offset), as numpy arrays."""

    def __init__(self, files, header, width):
        keys, where, offsets = array.array("Q"), array.array("i"), array.array("q")  # 20 bytes a row
        for n, path in enumerate(files):
            found = header_of(path)
            if found != header:
                raise SystemExit(f"error: {path} holds another sweep (columns {found}): "
                                 "move it or choose another --out")
            for at, line in record_lines(path):
                keys.append(key(next(csv.reader([line.decode()]))[:width]))
                where.append(n)
                offsets.append(at)
        self.files = list(files)
        self.keys = np.frombuffer(keys, dtype=np.uint64)
        self.where = np.frombuffer(where, dtype=np.int32)
        self.offsets = np.frombuffer(offsets, dtype=np.int64)
        self.sorted = np.sort(self.keys)

    def contains(self, k):
        if not len(self.sorted):
            return False
        i = np.searchsorted(self.sorted, np.uint64(k))
        return i < len(self.sorted) and self.sorted[i] == k


def stream_cases(path):
    """(header line, then the case lines) of a case file as text, one at a time."""
    with open(path, newline="") as f:
        yield from f


def resolve_cases(a, source, run_args, out):
    """The cases as `tailboom sweep` reads or draws them, checked against the FMU; sweep.csv's header."""
    with tempfile.TemporaryDirectory(prefix="tailboom-cases-") as d:
        drawn = os.path.join(d, "cases.csv")
        cmd = [a.binary, "sweep", *source, "--fmu", a.fmu, "--cases-out", drawn, *run_args]
        p = subprocess.run(cmd, capture_output=True, text=True)
        if p.returncode != 0:  # nothing written: a bad option leaves no DIR behind, as in `tailboom sweep`
            raise SystemExit(p.stderr.strip() or f"{cmd[0]} failed ({p.returncode})")
        (out / PARTS).mkdir(parents=True, exist_ok=True)
        target = out / PARTS / "cases.csv"
        shutil.move(drawn, target)
    return target, p.stdout


def concatenate(out, parts):
    """sweep.csv from the chunks of one sweep that ran whole: named by their first case, they are in
    case order already."""
    tmp = out / "sweep.csv.tmp"
    rows = 0
    with open(tmp, "wb") as w:
        for k, part in enumerate(parts):
            with open(part, "rb") as f:
                head = f.readline()
                if k == 0:
                    w.write(head)
                data = f.read()
                rows += data.count(b"\n")
                w.write(data)
    os.replace(tmp, out / "sweep.csv")
    shutil.rmtree(out / PARTS)
    return rows


def assemble(out, cases_path, header, width, whole):
    """sweep.csv from the old one and the chunks' files, in case order; rows of cases no longer in the
    case file stay, after the others (as `tailboom sweep` sorts)."""
    parts = sorted((out / PARTS).glob("chunk-*.csv"))
    old = [out / "sweep.csv"] if (out / "sweep.csv").exists() else []
    if whole and not old and parts:
        return concatenate(out, parts)
    done = Done(old + parts, header, width)
    lines = stream_cases(cases_path)
    next(lines)
    case_keys = np.fromiter((key(next(csv.reader([line]))) for line in lines), dtype=np.uint64)
    order = np.argsort(case_keys, kind="stable")  # equal cases: the first one's place
    sorted_keys = case_keys[order]
    i = np.minimum(np.searchsorted(sorted_keys, done.keys), max(len(sorted_keys) - 1, 0))
    found = (sorted_keys[i] == done.keys) if len(sorted_keys) else np.zeros(len(done.keys), bool)
    position = np.where(found, order[i] if len(order) else 0, np.iinfo(np.int64).max)
    rank = np.argsort(position, kind="stable")
    tmp = out / "sweep.csv.tmp"
    handles = [open(f, "rb") for f in done.files]
    try:
        with open(tmp, "wb") as w:
            if done.files:  # the header as the binary wrote it
                with open(done.files[0], "rb") as f:
                    w.write(f.readline())
            else:
                w.write((",".join(header) + "\n").encode())
            for r in rank:
                h = handles[done.where[r]]
                h.seek(done.offsets[r])
                w.write(h.readline())
    finally:
        for h in handles:
            h.close()
    os.replace(tmp, out / "sweep.csv")
    shutil.rmtree(out / PARTS)
    return len(rank)


class Sizer:
    """Cases per task (guided self-scheduling): each task at least enough cases that its fixed cost
    (the round trip to tailboom --serve, Dask's share) is under OVERHEAD_MOST of its work; the rest spread
    over two rounds of all threads, so that chunks shrink towards the end and the workers finish together;
    never so many that the fixed cost falls below OVERHEAD_LEAST, where a larger chunk gains nothing."""

    def __init__(self, fixed):
        self.fixed = fixed
        self.per_case = None  # s of work per case
        self.overhead = None  # s per task beyond its cases' work
        self.work = self.task = 0.0

    def measured(self, n, work, wall, task, fresh):
        """A chunk of n cases: s of its cases' work, of tailboom's wall time for it (the work and writing its
        rows), of the task; fresh: it started its thread's tailboom process."""
        self.work += work
        self.task += task
        # What a larger chunk saves: the cost of a task beyond tailboom's own time. Writing rows grows with
        # the chunk; starting a process is once per worker thread, not per task.
        if fresh:
            return
        per_case, overhead = work / max(n, 1), max(task - wall, 0.0) + DASK_TASK_COST
        a = 0.5 if self.per_case is not None else 1.0
        self.per_case = (1 - a) * (self.per_case or 0.0) + a * per_case
        self.overhead = (1 - a) * (self.overhead or 0.0) + a * overhead

    def next(self, remaining, threads):
        if self.fixed:
            return self.fixed
        share = math.ceil(remaining / (2 * threads))
        if self.per_case is None:
            return max(1, min(FIRST_CHUNK, share))
        per_case = max(self.per_case, 1e-9)
        least = math.ceil(self.overhead / (OVERHEAD_MOST * per_case))
        most = math.ceil(self.overhead / (OVERHEAD_LEAST * per_case))
        return max(1, min(most, max(least, share), 1_000_000))


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0],
                                epilog="Other options go to `tailboom sweep` as they are.")
    src = p.add_argument_group("cases, as `tailboom sweep` takes them")
    src.add_argument("--cases", help="CSV or TOML case file")
    src.add_argument("--grid", action="append", default=[], metavar="NAME=SPEC")
    src.add_argument("--sample", type=int, metavar="N")
    src.add_argument("--dist", action="append", default=[], metavar="NAME=DIST")
    src.add_argument("--lhs", action="store_true")
    src.add_argument("--seed")
    p.add_argument("--out", default="out")
    p.add_argument("--binary", default=str(ROOT / "target/release/tailboom"), help="the tailboom binary to send")
    p.add_argument("--fmu", default=str(ROOT / "target/fmu/TailBoom.fmu"))
    p.add_argument("--scheduler", help="address of a running scheduler, e.g. tcp://host:8786")
    p.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes")
    p.add_argument("--chunk", type=int, help="cases per task [default: sized from the measured overhead]")
    p.add_argument("--task-jobs", type=int, default=1, help="threads of one task's tailboom (one per Dask thread)")
    p.add_argument("--quiet", action="store_true", help="no progress")
    a, run_args = p.parse_known_args(argv)
    for bad in ("--jobs", "--map", "--map-metric", "--rows-out", "--cases-out"):
        if any(x == bad or x.startswith(bad + "=") for x in run_args):
            p.error(f"{bad} means nothing here (the Dask threads are the jobs)")
    source = []
    if a.cases:
        source += ["--cases", os.path.abspath(a.cases)]
    source += [x for g in a.grid for x in ("--grid", g)]
    if a.sample is not None:
        source += ["--sample", str(a.sample)]
    source += [x for d in a.dist for x in ("--dist", d)] + (["--lhs"] if a.lhs else [])
    source += ["--seed", a.seed] if a.seed is not None else []
    for path, what in ((a.binary, "the tailboom binary (cargo build --release -p tailboom-cli)"),
                       (a.fmu, "the FMU (cargo run --release -p fmu-build)")):
        if not os.path.isfile(path):
            p.error(f"{path} not found: {what}")

    out = pathlib.Path(a.out)
    cases_path, header_line = resolve_cases(a, source, run_args, out)  # every error of the options, before any run
    header = next(csv.reader([header_line]))
    with open(cases_path, newline="") as f:
        width = len(next(csv.reader(f)))
    old = [out / "sweep.csv"] if (out / "sweep.csv").exists() else []
    done = Done(old + sorted((out / PARTS).glob("chunk-*.csv")), header, width)
    lines = stream_cases(cases_path)
    case_header = next(lines)
    total = pending = sum(1 for _ in stream_cases(cases_path)) - 1
    if len(done.keys):  # what a resume leaves: a pass over the case file, nothing kept
        body = stream_cases(cases_path)
        next(body)
        pending = sum(1 for line in body if not done.contains(key(next(csv.reader([line])))))
        print(f"{out}: {total - pending} cases already there, {pending} to run")
    resuming = bool(len(done.keys))
    del done.keys, done.where, done.offsets  # only the sorted fingerprints are needed while running

    from dask.distributed import Client, LocalCluster, as_completed
    t0 = time.perf_counter()
    cluster = None if a.scheduler else LocalCluster(n_workers=a.workers, threads_per_worker=1, processes=True,
                                                    scheduler_kwargs={"dashboard": False})
    client = Client(a.scheduler or cluster)
    startup = time.perf_counter() - t0
    failed = ran = 0
    engine = None
    try:
        # The workers import this file by name (the plugin's class and the task live here).
        sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
        import dask_sweep
        client.upload_file(__file__)
        files = []
        for path, name in ((a.binary, "tailboom"), (a.fmu, "TailBoom.fmu")):
            data = pathlib.Path(path).read_bytes()
            files.append((hashlib.sha256(data).hexdigest(), name, data))
        engine = dask_sweep.Engine(files, run_args, a.task_jobs)
        client.register_plugin(engine, name=engine.name)
        del files, engine.files
        client.wait_for_workers(1, timeout=60)
        started = time.perf_counter()
        shipped = started - t0 - startup
        sizer = Sizer(a.chunk)
        queue = as_completed()
        inflight = {}
        left = pending
        chunks = index = 0
        last_shown = 0.0

        def threads():
            return max(1, sum(client.nthreads().values()))

        def submit():
            nonlocal left, chunks, index
            n = sizer.next(left, threads())
            text, count, first = [case_header], 0, None
            for line in lines:
                index += 1
                if resuming and done.contains(key(next(csv.reader([line])))):
                    continue
                first = index - 1 if first is None else first
                text.append(line)
                count += 1
                if count == n:
                    break
            if count == 0:
                return False
            left -= count
            f = client.submit(dask_sweep.run_chunk, engine.name, "".join(text), pure=False)
            inflight[f.key] = (first, count)
            chunks += 1
            queue.add(f)
            return True

        while len(inflight) < 2 * threads() and submit():
            pass
        for f in queue:
            first, count = inflight.pop(f.key)
            rows, n, bad, work, wall_, fresh, task = f.result()  # a chunk that failed raises here; rows written so far stay
            f.release()
            if n != count:
                raise RuntimeError(f"a chunk of {count} cases came back with {n} rows")
            if not rows.startswith(header_line):
                raise RuntimeError(f"a chunk came back with other columns: {rows.partition(chr(10))[0]}")
            failed += bad
            # named by its first case: a sweep that ran whole is these files in name order
            part = out / PARTS / f"chunk-{first:012d}-{time.time_ns()}.csv"
            tmp = part.with_suffix(".tmp")
            tmp.write_text(rows)
            os.replace(tmp, part)  # whole or not at all: a resume never sees half a chunk
            ran += n
            sizer.measured(n, work, wall_, task, fresh)
            while len(inflight) < 2 * threads() and submit():
                pass
            now = time.perf_counter()
            tty = sys.stderr.isatty()
            if not a.quiet and (now - last_shown > (0.5 if tty else 5.0) or not inflight):
                last_shown = now
                rate = ran / (now - started)
                eta = (pending - ran) / rate if rate else math.inf
                line = (f"dask sweep: {ran}/{pending} cases, {rate:.0f} cases/s, {eta:.0f} s left, "
                        f"{threads()} threads, {chunks} tasks")
                print(f"\r{line}   " if tty else line, end="\n" if not (tty and inflight) else "",
                      file=sys.stderr, flush=True)
        wall = time.perf_counter() - started
        used = threads()
    finally:
        if engine is not None:
            try:
                client.unregister_worker_plugin(engine.name)  # its tailboom processes end
            except Exception:
                pass
        client.close()
        if cluster is not None:
            cluster.close()
    t1 = time.perf_counter()
    rows = assemble(out, cases_path, header, width, whole=not resuming)
    assembled = time.perf_counter() - t1
    if ran:
        in_task = (sizer.task - sizer.work) / sizer.work if sizer.work else math.nan
        overall = (used * wall - sizer.work) / sizer.work if sizer.work else math.nan
        print(f"{ran} cases ({failed} failed) in {wall:.2f} s on the cluster: {ran / wall:.1f} cases/s; "
              f"{chunks} tasks; overhead per task {100 * in_task:.1f} % of its work, all told "
              f"{100 * overall:.1f} % ({used} threads x wall against the work); "
              f"{startup:.2f} s to start or reach the cluster, {shipped:.2f} s to ship the "
              f"binary and the FMU, {assembled:.2f} s to write sweep.csv")
    else:
        print("nothing to run")
    print(f"wrote {out / 'sweep.csv'} ({rows} rows)")


if __name__ == "__main__":
    main()
