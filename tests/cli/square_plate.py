"""The square plate of the Gmsh tests: an n x n grid of quads on an L x L
square (node numbers from 1, counter-clockwise quads) and its boundary as
4 n line segments, counter-clockwise from the corner at the origin."""


def plate(n, L):
    nodes = [(j * (n + 1) + i + 1, L * i / n, L * j / n) for j in range(n + 1) for i in range(n + 1)]
    quads = [(j * (n + 1) + i + 1, j * (n + 1) + i + 2, (j + 1) * (n + 1) + i + 2, (j + 1) * (n + 1) + i + 1)
             for j in range(n) for i in range(n)]
    ring = [j * (n + 1) + i + 1 for j, i in [(0, k) for k in range(n)] + [(k, n) for k in range(n)]
            + [(n, n - k) for k in range(n)] + [(n - k, 0) for k in range(n)]]
    lines = [(ring[k], ring[(k + 1) % len(ring)]) for k in range(len(ring))]
    return nodes, quads, lines
