#!/usr/bin/python3
"""The numpy peer of bench_learn: the same hybrid learning (Jang 1993) on the same data, written the
straightforward numpy way (vectorized over samples, numpy.linalg.lstsq for the consequents).

Same algorithm as src/learn: genfis1 grid partition of Bell terms; per epoch a batch least-squares solve
of the first-order Takagi-Sugeno consequents, training and checking RMSE, the snapshot with the lowest
checking RMSE kept, Jang's step-size rules (x1.1 after 4 decreases, x0.9 after two up-down alternations,
each counted from its last change), one normalized gradient step delta = -k g / ||g|| of the term shapes,
then the same constraints (centres ordered and inside the range, widths and slopes positive).
fuzzylite's activation threshold (rules below 1e-6 do not fire) applies as in the C++ network.

Usage: bench/anfis_numpy.py TRAIN.fld CHECK.fld [EPOCHS] [STEP_SIZE]
Prints the time of the training loop and the RMSEs of the kept epoch.
"""
import itertools
import sys
import time

import numpy as np

THRESHOLD = 1e-6


def read_fld(path):
    return np.loadtxt(path, skiprows=1, ndmin=2)


def genfis1(x, terms):
    low, high = x.min(axis=0), x.max(axis=0)
    centres = np.stack([np.linspace(low[j], high[j], terms) for j in range(x.shape[1])])
    widths = np.repeat(((high - low) / (2 * (terms - 1)))[:, None], terms, axis=1)
    slopes = np.full_like(centres, 2.0)
    rules = np.array(list(itertools.product(range(terms), repeat=x.shape[1])))  # first input slowest
    return low, high, centres, widths, slopes, rules


class Anfis:
    def __init__(self, x, terms):
        self.low, self.high, self.c, self.a, self.b, self.rules = genfis1(x, terms)
        self.n = x.shape[1]
        self.terms = terms
        # incidence[i, j * terms + t] = 1 when rule i reads term t of input j
        self.incidence = np.zeros((len(self.rules), self.n * terms))
        for i, rule in enumerate(self.rules):
            for j, t in enumerate(rule):
                self.incidence[i, j * terms + t] = 1.0
        self.theta = np.zeros((len(self.rules), self.n + 1))

    def memberships(self, x):
        u = (x[:, :, None] - self.c[None]) / self.a[None]  # samples x inputs x terms
        return 1.0 / (1.0 + np.abs(u) ** (2.0 * self.b[None])), u

    def strengths(self, mu):
        w = np.ones((mu.shape[0], len(self.rules)))
        for j in range(self.n):
            w *= mu[:, j, self.rules[:, j]]
        w[w < THRESHOLD] = 0.0
        return w

    def design(self, x, w):
        z = np.hstack([x, np.ones((x.shape[0], 1))])
        wbar = w / w.sum(axis=1, keepdims=True)
        return (wbar[:, :, None] * z[:, None, :]).reshape(x.shape[0], -1), z

    def predict(self, x):
        mu, _ = self.memberships(x)
        a, _ = self.design(x, self.strengths(mu))
        return a @ self.theta.ravel()

    def gradient(self, x, t, mu, u, w, y, z):
        s = w.sum(axis=1)
        f = z @ self.theta.T  # samples x rules
        de_dy = -2.0 * (t - y)
        g = (de_dy / s)[:, None] * (f - y[:, None]) * w  # dE/dW_i * W_i
        de_dmu = (g @ self.incidence).reshape(mu.shape) / mu
        power = np.abs(u) ** (2.0 * self.b[None])
        dmu_dpower = -mu * mu
        with np.errstate(divide="ignore", invalid="ignore"):
            log_u = np.where(u != 0.0, np.log(np.abs(u)), 0.0)
            dpower_da = -2.0 * self.b[None] * power / self.a[None]
            dpower_dc = np.where(u != 0.0, dpower_da / u, 0.0)
        gc = (de_dmu * dmu_dpower * dpower_dc).sum(axis=0)
        ga = (de_dmu * dmu_dpower * dpower_da).sum(axis=0)
        gb = (de_dmu * dmu_dpower * 2.0 * power * log_u).sum(axis=0)
        return gc, ga, gb

    def constrain(self):
        span = self.high - self.low
        self.a = np.maximum(self.a, 1e-6 * span[:, None])
        self.b = np.maximum(self.b, 1e-3)
        self.c = np.clip(self.c, self.low[:, None], self.high[:, None])
        self.c = np.maximum.accumulate(self.c, axis=1)  # genfis1's terms start in increasing order

    def snapshot(self):
        return self.c.copy(), self.a.copy(), self.b.copy(), self.theta.copy()

    def restore(self, s):
        self.c, self.a, self.b, self.theta = (v.copy() for v in s)


def rmse(y, t):
    return float(np.sqrt(np.mean((t - y) ** 2)))


def train(net, x, t, xc, tc, epochs, k):
    errors, best, kept = [], np.inf, None
    last_increase = last_decrease = 0
    for epoch in range(1, epochs + 1):
        mu, u = net.memberships(x)
        w = net.strengths(mu)
        a, z = net.design(x, w)
        net.theta = np.linalg.lstsq(a, t, rcond=None)[0].reshape(net.theta.shape)
        y = a @ net.theta.ravel()
        e = rmse(y, t)
        ec = rmse(net.predict(xc), tc)
        errors.append(e)
        if ec < best:
            best, kept = ec, (epoch, e, ec, net.snapshot())
        if epoch == epochs:
            break
        n = len(errors)
        h = errors[-5:]
        if n >= 5 + last_increase and h[0] > h[1] > h[2] > h[3] > h[4]:
            k *= 1.1
            last_increase = n - 1
        if n >= 5 + last_decrease and h[0] < h[1] > h[2] < h[3] > h[4]:
            k *= 0.9
            last_decrease = n - 1
        gc, ga, gb = net.gradient(x, t, mu, u, w, y, z)
        norm = np.sqrt((gc ** 2).sum() + (ga ** 2).sum() + (gb ** 2).sum())
        if norm > 0:
            net.c -= k * gc / norm
            net.a -= k * ga / norm
            net.b -= k * gb / norm
            net.constrain()
    net.restore(kept[3])
    return kept[:3]


def main():
    train_data, check_data = read_fld(sys.argv[1]), read_fld(sys.argv[2])
    epochs = int(sys.argv[3]) if len(sys.argv) > 3 else 500
    k = float(sys.argv[4]) if len(sys.argv) > 4 else 0.01
    x, t = train_data[:, :-1], train_data[:, -1]
    xc, tc = check_data[:, :-1], check_data[:, -1]
    net = Anfis(x, 2)
    start, start_cpu = time.perf_counter(), time.process_time()
    epoch, e, ec = train(net, x, t, xc, tc, epochs, k)
    seconds, cpu = time.perf_counter() - start, time.process_time() - start_cpu
    print(f"numpy: {epochs} epochs in {seconds:.3f} s ({cpu:.3f} s CPU); kept epoch {epoch}: "
          f"training RMSE {e:.6g}, checking RMSE {ec:.6g}")


if __name__ == "__main__":
    main()
