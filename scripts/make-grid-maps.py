#!/usr/bin/env python3
"""Draws the occupancy grids shipped in maps/grids/ (map_server YAML + PGM/PNG).

The maps are the project's own drawings, made from fixed seeds, so running this again
writes the same bytes:
  office     1000 x 1000 cells at 0.05 m: rooms off a corridor, doors, furniture; an
             unknown band outside the walls; PGM (P5); origin (-25, -25), yaw 0.
  warehouse   800 x 600 cells at 0.05 m: racks in rows with aisles, a loading bay;
             PNG; origin (10, 5) and yaw 0.3 rad (the grid is rotated).
  maze        401 x 401 cells at 0.1 m: a perfect maze of 2 m corridors; PGM with
             negate: 1 (white is occupied).
Usage: scripts/make-grid-maps.py [OUT_DIR]   (default maps/grids)
"""
import json
import math
import os
import random
import struct
import sys
import zlib

FREE, OCCUPIED, UNKNOWN = 254, 0, 205  # as map_server's map_saver writes them


class Canvas:
    """A grey image, row 0 at the top (as the file stores it)."""

    def __init__(self, width, height, value):
        self.width, self.height = width, height
        self.rows = [bytearray([value]) * width for _ in range(height)]

    def fill(self, x0, y0, x1, y1, value):
        """Cells x0 <= x < x1, y0 <= y < y1, y counted from the BOTTOM (map frame)."""
        x0, x1 = max(0, x0), min(self.width, x1)
        y0, y1 = max(0, y0), min(self.height, y1)
        for y in range(y0, y1):
            row = self.rows[self.height - 1 - y]
            row[x0:x1] = bytes([value]) * (x1 - x0)

    def pgm(self):
        header = b"P5\n# homotopath scripts/make-grid-maps.py\n%d %d\n255\n" % (self.width, self.height)
        return header + b"".join(bytes(r) for r in self.rows)

    def png(self):
        def chunk(tag, data):
            return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data))
        raw = b"".join(b"\0" + bytes(r) for r in self.rows)
        ihdr = struct.pack(">IIBBBBB", self.width, self.height, 8, 0, 0, 0, 0)
        return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(raw, 9))
                + chunk(b"IEND", b""))


def office():
    c = Canvas(1000, 1000, UNKNOWN)
    wall = 4  # 0.2 m
    # The building: 40 m x 40 m inside the 50 m square, unknown outside.
    x0, y0, x1, y1 = 100, 100, 900, 900
    c.fill(x0, y0, x1, y1, OCCUPIED)
    c.fill(x0 + wall, y0 + wall, x1 - wall, y1 - wall, FREE)
    # A corridor along the middle (3 m wide), rooms above and below it.
    cy0, cy1 = 470, 530
    c.fill(x0, cy0 - wall, x1, cy0, OCCUPIED)
    c.fill(x0, cy1, x1, cy1 + wall, OCCUPIED)
    rng = random.Random(20261219)
    room_edges = [x0, 260, 400, 560, 720, x1]
    door = 20  # 1 m
    for side in ("below", "above"):
        ry0, ry1 = (y0, cy0) if side == "below" else (cy1, y1)
        for i in range(1, len(room_edges) - 1):
            xe = room_edges[i]
            c.fill(xe - wall // 2, ry0, xe + wall // 2, ry1, OCCUPIED)
        for i in range(len(room_edges) - 1):
            ra, rb = room_edges[i], room_edges[i + 1]
            # The door from the corridor, at a seeded place along the room.
            d = rng.randrange(ra + 20, rb - 20 - door)
            if side == "below":
                c.fill(d, cy0 - wall, d + door, cy0, FREE)
            else:
                c.fill(d, cy1, d + door, cy1 + wall, FREE)
            # Furniture: a few desks and a table, kept off the door's approach.
            for _ in range(rng.randrange(2, 5)):
                w, h = rng.randrange(16, 40), rng.randrange(12, 30)
                fx = rng.randrange(ra + 24, max(ra + 25, rb - 24 - w))
                fy = rng.randrange(ry0 + 24, max(ry0 + 25, ry1 - 24 - h))
                if abs((fx + w / 2) - (d + door / 2)) < 50 and (
                        (side == "below" and fy + h > cy0 - 80) or (side == "above" and fy < cy1 + 80)):
                    continue
                c.fill(fx, fy, fx + w, fy + h, OCCUPIED)
    # A pillar pair in the corridor.
    c.fill(330, 495, 338, 503, OCCUPIED)
    c.fill(640, 495, 648, 503, OCCUPIED)
    return c


def warehouse():
    c = Canvas(800, 600, FREE)
    wall = 4
    c.fill(0, 0, 800, wall, OCCUPIED)
    c.fill(0, 600 - wall, 800, 600, OCCUPIED)
    c.fill(0, 0, wall, 600, OCCUPIED)
    c.fill(800 - wall, 0, 800, 600, OCCUPIED)
    # The loading bay's opening in the bottom wall, and its dock bumpers.
    c.fill(340, 0, 460, wall, FREE)
    c.fill(330, 0, 340, 12, OCCUPIED)
    c.fill(460, 0, 470, 12, OCCUPIED)
    # Racks: 1 m deep, 2.5 m aisles, in two blocks with a cross aisle.
    for block_y0, block_y1 in ((120, 280), (340, 540)):
        for x in range(60, 740, 70):
            c.fill(x, block_y0, x + 20, block_y1, OCCUPIED)
    # Pallets left in aisles.
    rng = random.Random(7)
    for _ in range(12):
        x, y = rng.randrange(90, 720), rng.randrange(130, 520)
        c.fill(x, y, x + 10, y + 10, OCCUPIED)
    return c


def maze():
    cells, pitch, wall = 20, 20, 3  # 20 x 20 maze cells of 2 m, walls 0.3 m
    size = cells * pitch + 1
    c = Canvas(size, size, FREE)
    rng = random.Random(42)
    # Walls between every pair of neighbouring maze cells, knocked down along a DFS tree.
    right = [[True] * cells for _ in range(cells)]
    up = [[True] * cells for _ in range(cells)]
    seen = [[False] * cells for _ in range(cells)]
    stack = [(0, 0)]
    seen[0][0] = True
    while stack:
        x, y = stack[-1]
        nbrs = [(x + dx, y + dy) for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1))
                if 0 <= x + dx < cells and 0 <= y + dy < cells and not seen[y + dy][x + dx]]
        if not nbrs:
            stack.pop()
            continue
        nx, ny = rng.choice(nbrs)
        if nx != x:
            right[y][min(x, nx)] = False
        else:
            up[min(y, ny)][x] = False
        seen[ny][nx] = True
        stack.append((nx, ny))
    for y in range(cells):
        for x in range(cells):
            px, py = x * pitch, y * pitch
            if right[y][x]:
                c.fill(px + pitch - wall // 2, py, px + pitch + wall - wall // 2, py + pitch + wall, OCCUPIED)
            if up[y][x]:
                c.fill(px, py + pitch - wall // 2, px + pitch + wall, py + pitch + wall - wall // 2, OCCUPIED)
    c.fill(0, 0, size, wall, OCCUPIED)
    c.fill(0, 0, wall, size, OCCUPIED)
    c.fill(0, size - wall, size, size, OCCUPIED)
    c.fill(size - wall, 0, size, size, OCCUPIED)
    # negate: 1 in the YAML: white is occupied in the file.
    for r in c.rows:
        for i in range(len(r)):
            r[i] = 255 - r[i]
    return c


# Queries per map in cells (x, y from the bottom-left), each end free within ROBOT_RADIUS
# plus a cell; written to queries.json in world units for the benchmarks and the docs.
ROBOT_RADIUS = 0.25
QUERIES = {
    "office": [((180, 150), (820, 850)), ((130, 500), (870, 500)), ((850, 140), (150, 860)),
               ((480, 300), (480, 700)), ((300, 850), (600, 150))],
    "warehouse": [((40, 40), (760, 560)), ((95, 200), (725, 460)), ((400, 20), (400, 580)),
                  ((760, 300), (30, 300)), ((165, 400), (585, 160))],
    "maze": [((10, 10), (390, 390)), ((390, 10), (10, 390)), ((190, 190), (10, 10)),
             ((10, 210), (390, 190))],
}


def check_free(canvas, negate, cell, resolution):
    reach = int(math.ceil(ROBOT_RADIUS / resolution)) + 1
    x, y = cell
    for dy in range(-reach, reach + 1):
        for dx in range(-reach, reach + 1):
            if dx * dx + dy * dy > reach * reach:
                continue
            v = canvas.rows[canvas.height - 1 - (y + dy)][x + dx]
            if negate:
                v = 255 - v
            if v != FREE:
                raise SystemExit(f"query end {cell} is not free within the robot radius")


def to_world(cell, resolution, origin):
    # The centre of cell (x, y): origin + R(yaw) (x + 0.5, y + 0.5) resolution.
    u, v = (cell[0] + 0.5) * resolution, (cell[1] + 0.5) * resolution
    c, s = math.cos(origin[2]), math.sin(origin[2])
    return [round(origin[0] + c * u - s * v, 6), round(origin[1] + s * u + c * v, 6)]


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "maps", "grids")
    os.makedirs(out, exist_ok=True)
    maps = [
        ("office", office(), "pgm", 0.05, (-25.0, -25.0, 0.0), 0),
        ("warehouse", warehouse(), "png", 0.05, (10.0, 5.0, 0.3), 0),
        ("maze", maze(), "pgm", 0.1, (0.0, 0.0, 0.0), 1),
    ]
    queries = {}
    for name, canvas, kind, resolution, origin, negate in maps:
        image = f"{name}.{kind}"
        with open(os.path.join(out, image), "wb") as f:
            f.write(canvas.pgm() if kind == "pgm" else canvas.png())
        with open(os.path.join(out, f"{name}.yaml"), "w") as f:
            f.write(f"image: {image}\nresolution: {resolution}\n"
                    f"origin: [{origin[0]}, {origin[1]}, {origin[2]}]\nnegate: {negate}\n"
                    "occupied_thresh: 0.65\nfree_thresh: 0.196\n")
        print(f"{out}/{name}.yaml: {canvas.width} x {canvas.height} cells, {image}")
        entries = []
        for a, b in QUERIES[name]:
            check_free(canvas, negate, a, resolution)
            check_free(canvas, negate, b, resolution)
            entries.append({"start": to_world(a, resolution, origin),
                            "goal": to_world(b, resolution, origin)})
        queries[f"{name}.yaml"] = entries
    with open(os.path.join(out, "queries.json"), "w") as f:
        f.write('{\n "robot_radius": %s,\n "maps": {\n' % ROBOT_RADIUS)
        blocks = []
        for name, entries in queries.items():
            lines = ",\n".join("   " + json.dumps(e) for e in entries)
            blocks.append('  "%s": [\n%s\n  ]' % (name, lines))
        f.write(",\n".join(blocks) + "\n }\n}\n")


if __name__ == "__main__":
    main()
