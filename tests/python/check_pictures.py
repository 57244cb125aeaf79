"""Open granular's pictures with the programs users open them with: a PDF rasterised by poppler's pdftoppm (the
page's size, not blank, the colour bar's yellow and dark blue present), a PNG and movies (GIF, animated PNG) decoded
by Pillow (frame count, looping, every frame drawn).

Usage: python3 tests/python/check_pictures.py PICTURE.pdf PICTURE.png FRAMES MOVIE.gif [MOVIE.png ...]
"""
import re
import subprocess
import sys
import tempfile
from pathlib import Path

from PIL import Image


def colours(image):
    """Whether the picture is drawn and has the colour bar's ends (viridis yellow and dark blue)."""
    raw = image.convert("RGB").tobytes()
    pixels = list(zip(raw[0::3], raw[1::3], raw[2::3]))
    drawn = sum(1 for p in pixels if p != (255, 255, 255))
    yellow = any(r > 200 and g > 180 and b < 100 for r, g, b in pixels)
    blue = any(r < 100 and g < 60 and b > 60 for r, g, b in pixels)
    return drawn, yellow, blue


def check_pdf(path):
    text = Path(path).read_bytes().decode("latin-1")
    box = [float(v) for v in re.search(r"/MediaBox \[([^\]]+)\]", text).group(1).split()]
    with tempfile.TemporaryDirectory() as tmp:
        # 72 dpi: one pixel per point.
        subprocess.run(["pdftoppm", "-r", "72", "-png", "-singlefile", path, f"{tmp}/page"], check=True)
        page = Image.open(f"{tmp}/page.png")
        page.load()
    assert abs(page.size[0] - box[2]) <= 1 and abs(page.size[1] - box[3]) <= 1, (page.size, box)
    drawn, yellow, blue = colours(page)
    assert drawn > page.size[0] * page.size[1] / 100 and yellow and blue, (path, drawn, yellow, blue)
    print(f"pdftoppm: {path}: one page {page.size[0]} × {page.size[1]} pt, drawn, colour bar present")


def check_png(path):
    image = Image.open(path)
    drawn, yellow, blue = colours(image)
    assert image.mode == "RGBA" and drawn > 1000 and yellow and blue, (path, image.mode, drawn, yellow, blue)
    print(f"Pillow: {path}: {image.size[0]} × {image.size[1]} px, {image.info.get('dpi')} dpi, drawn")


def check_movie(path, frames):
    movie = Image.open(path)
    assert movie.n_frames == frames, (path, movie.n_frames, frames)
    assert movie.info.get("loop") == 0, "loops forever"
    for k in range(movie.n_frames):
        movie.seek(k)
        drawn, _, _ = colours(movie)
        assert drawn > 100, (path, k)
    print(f"Pillow: {path}: {movie.n_frames} frames, {movie.info['duration']} ms each, looping")


if __name__ == "__main__":
    pdf, png, frames, *movies = sys.argv[1:]
    check_pdf(pdf)
    check_png(png)
    for movie in movies:
        check_movie(movie, int(frames))
