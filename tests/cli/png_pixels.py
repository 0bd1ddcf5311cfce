"""The pixels of a PNG for the command-line tests, decoded by ffmpeg (packages.txt).

An independent decoder (not kinviz's own) and fast: a decoder written in Python spent most of
cli.figure_test's time unfiltering a 3200x2000 figure byte by byte.
"""
import struct
import subprocess


def rgba(path):
    """Width, height and the RGBA bytes, row by row, of an 8-bit RGB or RGBA PNG (alpha 255
    for a PNG without an alpha channel)."""
    with open(path, "rb") as f:
        head = f.read(29)
    assert head[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    w, h, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", head[16:29])
    assert depth == 8 and ctype in (2, 6) and interlace == 0, (depth, ctype, interlace)
    pixels = subprocess.run(
        ["ffmpeg", "-v", "error", "-i", path, "-f", "rawvideo", "-pix_fmt", "rgba", "-"],
        check=True, stdout=subprocess.PIPE).stdout
    assert len(pixels) == 4 * w * h, (len(pixels), w, h)
    return w, h, pixels


def rows(path):
    """Width, height, bytes per pixel (4) and the rows of the PNG as RGBA bytes."""
    w, h, pixels = rgba(path)
    stride = 4 * w
    return w, h, 4, [pixels[y * stride:(y + 1) * stride] for y in range(h)]
