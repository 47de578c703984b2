# The machine's own wake-up latency, as a baseline for bench/gui_stall: a plain loop of 2 ms sleeps (no Qt, no
# project code) for SECONDS, printing the gap percentiles and every gap over 20 ms with the part of it this thread
# spent runnable, waiting for a CPU (/proc/thread-self/schedstat; Linux).  python3 bench/wakeup_latency.py SECONDS
import time, sys
def wait_ms():
    with open("/proc/thread-self/schedstat") as f: return int(f.read().split()[1]) / 1e6
end = time.monotonic() + float(sys.argv[1])
last = time.monotonic(); w_last = wait_ms(); gaps = []; big = []
while last < end:
    time.sleep(0.002)
    now = time.monotonic(); w = wait_ms()
    g = (now - last) * 1e3; gaps.append(g)
    if g > 20: big.append((round(g, 1), round(w - w_last, 1)))
    last, w_last = now, w
gaps.sort()
print("n %d median %.2f p99 %.2f max %.1f ms; gaps > 20 ms as (gap ms, run-queue wait ms): %s"
      % (len(gaps), gaps[len(gaps) // 2], gaps[int(len(gaps) * 0.99)], gaps[-1], big[:20]))
