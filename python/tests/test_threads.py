"""Thread safety: two Python threads trimming at once give the results of one, and the GIL is
released while the model runs."""

import threading
import time

from conftest import assert_same

import rotorcraft

REPEATS = 5


def test_two_threads_trimming_at_once_give_the_results_of_one():
    cases = [dict(speed_kt=60, blades="real"), dict(speed_kt=100, blades="real")]
    alone = [rotorcraft.trim("bo105", **c).to_dict() for c in cases]
    results = [None, None]
    ticks = []
    done = threading.Event()

    def ticker():
        while not done.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    def work(i):
        results[i] = [rotorcraft.trim("bo105", **cases[i]).to_dict() for _ in range(REPEATS)]

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    tick = threading.Thread(target=ticker)
    tick.start()
    start = time.perf_counter()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    end = time.perf_counter()
    done.set()
    tick.join()
    for runs, a in zip(results, alone):
        for r in runs:
            assert_same(r, a)
    # Python ran while the trims were in Rust: the ticker kept ticking (with the GIL held by
    # the trims it would tick only between them, 2 x REPEATS times at most).
    inside = [t for t in ticks if start < t < end]
    possible = (end - start) / 0.0012
    assert len(inside) > max(0.25 * possible, 4 * REPEATS), (len(inside), possible)
