"""``same(a, b)``: bit-identical comparison of nested observation / reward / info structures, for the
tests that check determinism (a pickled or batched environment against a fresh single one)."""
import numpy as np


def same(a, b) -> bool:
    """True when ``a`` and ``b`` are equal bit for bit: the same keys, lengths, dtypes, shapes and bytes
    (NaN equal to NaN), recursively through dicts, tuples and lists."""
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(same(a[k], b[k]) for k in a)
    if isinstance(a, (tuple, list)):
        return len(a) == len(b) and all(same(x, y) for x, y in zip(a, b))
    if isinstance(a, np.ndarray):
        return a.dtype == b.dtype and a.shape == b.shape and a.tobytes() == b.tobytes()
    return type(a) is type(b) and (a == b or (a != a and b != b))
