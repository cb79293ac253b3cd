#!/usr/bin/python3
"""The DQN example's cost per step with this machine's BLAS and with the reference BLAS
(examples/dqn/README.md, Setup): a forward pass of one observation and a gradient update of a
batch of 128 on dqn.py's 13-128-128-7 network, one thread. Debian's python3-torch takes its BLAS
through the libblas.so.3 alternative; the reference arm runs the same loop with
LD_LIBRARY_PATH=/usr/lib/x86_64-linux-gnu/blas, where Debian's reference libblas.so.3 lives. The
arms alternate, each in a process of its own, --rounds times; medians and their ratio are printed.

    /usr/bin/python3 bench/dqn_update_bench.py [--updates 1000] [--rounds 3]
"""
import argparse
import importlib.util
import json
import os
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REFERENCE = "/usr/lib/x86_64-linux-gnu/blas"


def load_example_dqn():
    """examples/dqn/dqn.py, a script's module rather than the package's, loaded from its file."""
    path = os.path.join(os.path.dirname(HERE), "examples", "dqn", "dqn.py")
    spec = importlib.util.spec_from_file_location("dqn", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def measure(updates):
    """One round in this process: (forward us, update us)."""
    import torch
    dqn = load_example_dqn()
    torch.set_num_threads(1)
    torch.manual_seed(0)
    net = dqn.q_network(dqn.HYPERPARAMETERS["hidden"])
    opt = torch.optim.Adam(net.parameters(), lr=5e-4)
    one, batch = torch.randn(dqn.OBSERVATION), torch.randn(128, dqn.OBSERVATION)
    t = time.perf_counter()
    for _ in range(updates):
        with torch.no_grad():
            net(one)
    forward = (time.perf_counter() - t) / updates * 1e6
    t = time.perf_counter()
    for _ in range(updates):
        loss = net(batch).pow(2).mean()
        opt.zero_grad()
        loss.backward()
        opt.step()
    return forward, (time.perf_counter() - t) / updates * 1e6


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--updates", type=int, default=1000)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    a = ap.parse_args()
    if a.child:
        print(json.dumps(measure(a.updates)))
        return
    base = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1")
    arms = {"installed": base,
            "reference": dict(base, LD_LIBRARY_PATH=REFERENCE + os.pathsep + base.get("LD_LIBRARY_PATH", ""))}
    times = {k: [] for k in arms}
    for _ in range(a.rounds):
        for name, env in arms.items():
            out = subprocess.run([sys.executable, os.path.abspath(__file__), "--child", "--updates",
                                  str(a.updates)], env=env, capture_output=True, text=True, check=True)
            times[name].append(json.loads(out.stdout))
    print(f"libblas.so.3 -> {os.path.realpath('/usr/lib/x86_64-linux-gnu/libblas.so.3')}; "
          f"reference: {REFERENCE}/libblas.so.3")
    med = {}
    for name, t in times.items():
        med[name] = (statistics.median(f for f, _ in t), statistics.median(u for _, u in t))
        print(f"{name:>9}: forward {med[name][0]:7.1f} us, update (batch 128) {med[name][1]:7.1f} us "
              f"(median of {a.rounds} rounds of {a.updates})")
    print(f"update, reference / installed = {med['reference'][1] / med['installed'][1]:.2f}")


if __name__ == "__main__":
    main()
