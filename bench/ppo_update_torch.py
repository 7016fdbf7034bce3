"""PyTorch reference for bench_ppo_update: the same PPO epoch, same shapes.

One epoch: sample 100 of 10,000 transitions, critic step on the TD error
against the target critic, advantage (lambda = 0) from the updated critic,
actor step on the clipped surrogate plus entropy bonus, and a soft target
update after every 2nd epoch. Prints "epochs_per_second: <x>".
"""
import argparse
import copy
import math
import sys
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


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--dimension", type=int, default=4)
    parser.add_argument("--epochs", type=int, default=1000)
    parser.add_argument("--warmup", type=int, default=50)
    args = parser.parse_args()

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
    start = time.perf_counter()
    for h in range(1, args.epochs + 1):
        epoch(h)
    elapsed = time.perf_counter() - start
    print(f"torch {torch.__version__}, threads {torch.get_num_threads()}")
    print(f"epochs_per_second: {args.epochs / elapsed:.3f}")


if __name__ == "__main__":
    main()
