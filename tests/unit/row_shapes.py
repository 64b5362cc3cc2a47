"""Hand-built rows for routing tests (the decomposition has its own tests)."""

from uavcoverage.plugin.core.geometry.rows import Row


def triangle(rows: int, width: float = 600.0, spacing: float = 100.0) -> tuple[Row, ...]:
    """Rows across a triangle of base ``width`` on y = 0 and apex at y = rows·spacing, one per line."""
    height = rows * spacing
    out = []
    for i in range(rows):
        y = spacing * (i + 0.5)
        half = width / 2 * (1 - y / height)
        out.append(Row(i + 1, (width / 2 - half, y), (width / 2 + half, y), i + 1))
    return tuple(out)
