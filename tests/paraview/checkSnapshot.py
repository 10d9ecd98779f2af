"""Checks a picture of postprocessing/bin/cfdDemSnapshot against the run's HDF5 file: that
the voidage and the particles of the last snapshot are drawn where they are, not only that
the picture has colours.
    checkSnapshot.py <cfdDem.h5> <snapshot.png>
The picture's geometry is the one snapshot.py sets up, written here from its description: a
parallel projection along y whose view is 1.04 times the mesh's height, centred on the gas
panel and the particles' panel beside it (shifted by 1.4 mesh widths in x).
- gas: on the cells of the front row (nearest the camera), the pixel at each cell's centre
  is coloured (not white) and redder the higher its voidage (ParaView's Cool to Warm map,
  blue at 0.35, grey at the middle, red at 1). Redder is (red - blue) / (red + green +
  blue): it rises along that map from end to end, where red - blue alone saturates at both
  ends, and the lighting's shading divides out. Their rank correlation must exceed 0.9;
- particles: at least 95 % of them have a coloured (not white) pixel within a pixel of where
  they project, and the particles' panel above the highest one is at least 99 % white.
Prints one CHECK line per check; exits 1 on a failure."""
import sys
import warnings

import h5py
import matplotlib.image as image
import numpy as np
from scipy.stats import spearmanr


def spearman(a, b):
    """Spearman's rank correlation, NaN where either side is constant (no order to compare:
    it fails every threshold)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")   # scipy's ConstantInputWarning: the NaN says it
        return float(spearmanr(a, b).statistic)


def main(h5_path, png_path):
    picture = image.imread(png_path)[..., :3]
    rows, cols = picture.shape[:2]
    with h5py.File(h5_path, "r") as f:
        points = f["mesh/points"][:]
        centres = f["mesh/cellCentres"][:]
        last = f["snapshots"][sorted(k for k in f["snapshots"] if k != "time")[-1]]
        voidage = last["gas/voidage"][:]
        if "particles" not in last:
            print("CHECK the last snapshot has particles: FAIL (snapshot.py draws them at the last time)")
            return 1
        positions = last["particles/position"][:]
    lo, hi = points.min(axis=0), points.max(axis=0)
    width, height = hi[0] - lo[0], hi[2] - lo[2]
    scale = rows / (1.04 * height)  # pixels a metre
    centre_x = lo[0] + (2.4 * width) / 2
    centre_z = lo[2] + height / 2

    def pixel(x, z):
        return (np.floor(rows / 2 - (z - centre_z) * scale).astype(int),
                np.floor(cols / 2 + (x - centre_x) * scale).astype(int))

    failures = 0
    front = centres[:, 1] <= centres[:, 1].min() + 1e-9
    r, c = pixel(centres[front, 0], centres[front, 2])
    coloured = np.any(picture < 0.95, axis=2)
    rgb = picture[r, c]
    redness = (rgb[:, 0] - rgb[:, 2]) / np.maximum(rgb.sum(axis=1), 1e-6)
    rho = spearman(voidage[front], redness)
    drawn = coloured[r, c].mean()
    ok = rho > 0.9 and drawn == 1
    failures += not ok
    print(f"CHECK the gas panel shows the voidage at its cells: {'PASS' if ok else 'FAIL'} "
          f"rank correlation {rho:.3f} over {front.sum()} front cells (needs > 0.9), "
          f"{drawn:.3f} of them coloured (needs all)")

    shifted = positions[:, 0] + 1.4 * width
    r, c = pixel(shifted, positions[:, 2])
    inside = (r >= 1) & (r < rows - 1) & (c >= 1) & (c < cols - 1)
    near = np.zeros(len(r), dtype=bool)
    for dr in (-1, 0, 1):
        for dc in (-1, 0, 1):
            near[inside] |= coloured[r[inside] + dr, c[inside] + dc]
    share = near.mean()
    ok = share >= 0.95
    failures += not ok
    print(f"CHECK the particles' panel draws the particles where they are: {'PASS' if ok else 'FAIL'} "
          f"{share:.3f} of {len(r)} particles on a coloured pixel (needs >= 0.95)")

    top_row, _ = pixel(lo[0], positions[:, 2].max())
    roof_row, left = pixel(lo[0] + 1.4 * width, hi[2])
    _, right = pixel(hi[0] + 1.4 * width, hi[2])
    above = coloured[max(roof_row, 0):max(top_row - 3, 0), left:right]
    white = 1 - above.mean() if above.size else 0.0
    ok = above.size > 0 and white >= 0.99
    failures += not ok
    print(f"CHECK the particles' panel is empty above the particles: {'PASS' if ok else 'FAIL'} "
          f"{white:.3f} of {above.size} pixels white (needs >= 0.99)")
    return 1 if failures else 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2]))
