"""PyTorch reference for bench_ppo_update: the same PPO epoch, same shapes.

One epoch: sample 100 of 10,000 transitions, critic step on the TD error
against the target critic, advantage (lambda = 0) from the updated critic,
actor step on the clipped surrogate plus entropy bonus, and a soft target
update after every 2nd epoch. Prints the BLAS library PyTorch loaded and
"epochs_per_second: <x>".

--blas default runs on the system's libblas.so.3 (Debian's alternative:
ATLAS here). --blas openblas fetches Debian's libopenblas0-pthread with
`apt-get download` into a cache folder outside the source tree (once),
extracts it with dpkg-deb and runs itself again with LD_LIBRARY_PATH on its
openblas-pthread folder and OPENBLAS_NUM_THREADS=1.
"""
import argparse
import copy
import glob
import math
import os
import subprocess
import sys
import tempfile
import time

try:
    import torch
    from torch import nn
except ImportError:
    print("torch: not available")
    sys.exit(3)


class NegativeReLU(nn.Module):
    def forward(self, x):
        return -torch.relu(x)


def network(dimension, head):
    return nn.Sequential(nn.Linear(dimension, 400), nn.Tanh(), nn.Linear(400, 300), nn.Tanh(),
                         nn.Linear(300, 1), head)


OPENBLAS_PACKAGE = "libopenblas0-pthread"


def openblas_folder():
    """The openblas-pthread folder of the extracted Debian package."""
    cache = os.path.join(os.environ.get("XDG_CACHE_HOME", tempfile.gettempdir()),
                         "ppo_tracking_openblas")
    folder = glob.glob(os.path.join(cache, "root", "usr", "lib", "*", "openblas-pthread"))
    if folder:
        return folder[0]
    os.makedirs(cache, exist_ok=True)
    subprocess.run(["apt-get", "download", OPENBLAS_PACKAGE], cwd=cache, check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    package = sorted(glob.glob(os.path.join(cache, OPENBLAS_PACKAGE + "_*.deb")))[-1]
    subprocess.run(["dpkg-deb", "-x", package, os.path.join(cache, "root")], check=True)
    return glob.glob(os.path.join(cache, "root", "usr", "lib", "*", "openblas-pthread"))[0]


def run_on_openblas():
    """Runs this script again with OpenBLAS as libblas.so.3; returns its exit status."""
    environment = dict(os.environ, OPENBLAS_NUM_THREADS="1", PPO_TRACKING_TORCH_BLAS="openblas")
    environment["LD_LIBRARY_PATH"] = ":".join(
        filter(None, [openblas_folder(), os.environ.get("LD_LIBRARY_PATH")]))
    arguments = [a for a in sys.argv[1:] if a not in ("--blas", "openblas")]
    return subprocess.run([sys.executable, sys.argv[0]] + arguments, env=environment).returncode


def loaded_blas():
    with open("/proc/self/maps") as maps:
        names = {line.split()[-1] for line in maps if "blas" in line or "atlas" in line}
    return ", ".join(sorted(os.path.realpath(n) for n in names if n.startswith("/"))) or "none"


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--dimension", type=int, default=4)
    parser.add_argument("--epochs", type=int, default=1000)
    parser.add_argument("--warmup", type=int, default=50)
    parser.add_argument("--blas", choices=["default", "openblas"], default="default")
    args = parser.parse_args()
    if args.blas == "openblas" and os.environ.get("PPO_TRACKING_TORCH_BLAS") != "openblas":
        sys.exit(run_on_openblas())

    torch.set_num_threads(1)
    torch.manual_seed(0)
    gamma, clip, tau, entropy_coefficient, period = 0.7, 0.1, 0.001, 0.01, 2
    batch, capacity, dimension = 100, 10000, args.dimension

    actor = network(dimension, nn.ReLU())
    with torch.no_grad():
        actor[4].bias.fill_(20.0)
    log_std = nn.Parameter(torch.tensor([math.log(10.0)]))
    critic = network(dimension, NegativeReLU())
    target = copy.deepcopy(critic)
    for p in target.parameters():
        p.requires_grad_(False)
    actor_optimiser = torch.optim.Adam(list(actor.parameters()) + [log_std], lr=5e-5)
    critic_optimiser = torch.optim.Adam(critic.parameters(), lr=1.5e-3)

    states = torch.randn(capacity, dimension)
    next_states = torch.randn(capacity, dimension)
    actions = 20.0 + 10.0 * torch.randn(capacity, 1)
    rewards = -torch.rand(capacity, 1)
    with torch.no_grad():
        mean = actor(states)
        old_log_probabilities = (-0.5 * ((actions - mean) / log_std.exp()) ** 2 - log_std
                                 - 0.5 * math.log(2 * math.pi))
    half_log_2_pi_e = 0.5 * math.log(2 * math.pi * math.e)

    def epoch(h):
        index = torch.randint(0, capacity, (batch,))
        s, s_next = states[index], next_states[index]
        u, r, log_p_old = actions[index], rewards[index], old_log_probabilities[index]

        # Critic: C = mean (r + gamma V'(s') - V(s))^2
        with torch.no_grad():
            td_target = r + gamma * target(s_next)
        critic_loss = ((td_target - critic(s)) ** 2).mean()
        critic_optimiser.zero_grad()
        critic_loss.backward()
        critic_optimiser.step()

        # Advantage from the updated critic (GAE, lambda = 0: the TD error)
        with torch.no_grad():
            values = critic(torch.cat([s, s_next]))
            advantage = r + gamma * values[batch:] - values[:batch]

        # Actor: maximise J = mean min(p A, clip(p) A) + mu S
        mean = actor(s)
        log_p = -0.5 * ((u - mean) / log_std.exp()) ** 2 - log_std - 0.5 * math.log(2 * math.pi)
        ratio = torch.exp(log_p - log_p_old)
        surrogate = torch.min(ratio * advantage, torch.clamp(ratio, 1 - clip, 1 + clip) * advantage)
        entropy = half_log_2_pi_e + log_std
        actor_loss = -(surrogate.mean() + entropy_coefficient * entropy.sum())
        actor_optimiser.zero_grad()
        actor_loss.backward()
        actor_optimiser.step()

        if h % period == 0:
            with torch.no_grad():
                for t, p in zip(target.parameters(), critic.parameters()):
                    t.mul_(1 - tau).add_(p, alpha=tau)

    for h in range(1, args.warmup + 1):
        epoch(h)
    # As bench_ppo_update times ours: CPU time of this thread (the cores are
    # shared), best of 10 rounds.
    rounds, per_round = 10, max(1, args.epochs // 10)
    elapsed, h = float("inf"), args.warmup
    for _ in range(rounds):
        start = time.thread_time()
        for _ in range(per_round):
            h += 1
            epoch(h)
        elapsed = min(elapsed, time.thread_time() - start)
    print(f"torch {torch.__version__}, threads {torch.get_num_threads()}, BLAS {loaded_blas()}")
    print(f"epochs_per_second: {per_round / elapsed:.3f}")


if __name__ == "__main__":
    main()
