#!/usr/bin/python3
"""Plots for docs/stability.md from the CSV series `isd stress` writes.

Run by `isd stress` as: /usr/bin/python3 src/sh_cli/plot_stability.py DATA_DIR OUT_DIR
(needs matplotlib: apt-get install python3-matplotlib).
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402


def read(data_dir, name):
    with open(os.path.join(data_dir, name + '.csv')) as f:
        rows = list(csv.DictReader(f))
    return {key: [float(r[key]) for r in rows] for key in rows[0]} if rows else {}


def main():
    data_dir, out_dir = sys.argv[1], sys.argv[2]
    sh = read(data_dir, 'sh_error')
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.semilogy(sh['l'], [max(v, 1e-18) for v in sh['float_vs_double']], label='float vs double')
    pts = [(l, v) for l, v in zip(sh['l'], sh['double_vs_mpmath']) if not math.isnan(v)]
    if pts:
        ax.semilogy([p[0] for p in pts], [max(p[1], 1e-18) for p in pts], 'o-', label='double vs mpmath')
    for level in (1e-4, 1e-3, 1e-12):
        ax.axhline(level, color='grey', lw=0.5, ls='--')
    ax.set_xlabel('degree l')
    ax.set_ylabel('max error / sqrt((2l+1)/4pi)')
    ax.set_title('SH evaluation error')
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, 'stability_sh_error.png'), dpi=110)

    cond = read(data_dir, 'cond_curve')
    fig, ax = plt.subplots(figsize=(7, 4))
    for key, label in (('optimised_min_norm', 'shipped, minimum norm'),
                       ('optimised_square_prefix', 'shipped, square prefix'),
                       ('random_min_norm', 'random, minimum norm'),
                       ('fibonacci_min_norm', 'Fibonacci, minimum norm')):
        ax.semilogy(cond['l'], [min(v, 1e17) for v in cond[key]], label=label)
    ax.set_xlabel('band l')
    ax.set_ylabel('cond(M_l)')
    ax.set_title('Conditioning, one set of 2L+1 directions, L = %d' % int(max(cond['l'])))
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, 'stability_cond.png'), dpi=110)

    isd = read(data_dir, 'isd_error')
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
    for ax, key, title in ((axes[0], 'double_error', 'double'), (axes[1], 'float_error', 'float')):
        for lmax in sorted(set(isd['L'])):
            xs = [s for s, l in zip(isd['sigma_major'], isd['L']) if l == lmax]
            ys = [max(e, 1e-17) for e, l in zip(isd[key], isd['L']) if l == lmax]
            ax.loglog(xs, ys, 'o', label='L = %d' % lmax, alpha=0.7)
        ax.set_xlabel('sigma_major (rad)')
        ax.set_title('ISD vs brute force, ' + title)
    axes[0].set_ylabel('|error| / mean radiance')
    axes[1].legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, 'stability_isd_error.png'), dpi=110)


if __name__ == '__main__':
    main()
