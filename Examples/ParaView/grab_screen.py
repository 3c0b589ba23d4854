"""Saves the whole X screen (root window) as a PNG, with libX11 through ctypes.

usage: DISPLAY=:N python3 grab_screen.py OUT.png
       DISPLAY=:N python3 grab_screen.py --check     (exit 0 when the display answers)

For gui_screenshot.sh: ParaView's SaveScreenshot saves views, not the main window with its
menus and panels, and xwd/ImageMagick would be extra packages. Needs a 24- or 32-bit TrueColor
screen (Xvfb -screen 0 WxHx24).
"""
import ctypes
import ctypes.util
import struct
import sys
import zlib


class XImage(ctypes.Structure):
    # The leading fields of Xlib's XImage (X11/Xlib.h), up to the colour masks.
    _fields_ = [("width", ctypes.c_int), ("height", ctypes.c_int), ("xoffset", ctypes.c_int),
        ("format", ctypes.c_int), ("data", ctypes.POINTER(ctypes.c_ubyte)),
        ("byte_order", ctypes.c_int), ("bitmap_unit", ctypes.c_int),
        ("bitmap_bit_order", ctypes.c_int), ("bitmap_pad", ctypes.c_int),
        ("depth", ctypes.c_int), ("bytes_per_line", ctypes.c_int),
        ("bits_per_pixel", ctypes.c_int), ("red_mask", ctypes.c_ulong),
        ("green_mask", ctypes.c_ulong), ("blue_mask", ctypes.c_ulong)]


def libx11():
    return ctypes.CDLL(ctypes.util.find_library("X11") or "libX11.so.6")


def display_answers():
    x11 = libx11()
    x11.XOpenDisplay.restype = ctypes.c_void_p
    x11.XCloseDisplay.argtypes = [ctypes.c_void_p]
    display = x11.XOpenDisplay(None)
    if display:
        x11.XCloseDisplay(display)
    return bool(display)


def grab():
    """(width, height, rows of RGB bytes) of the default screen."""
    x11 = libx11()
    x11.XOpenDisplay.restype = ctypes.c_void_p
    x11.XDefaultRootWindow.restype = ctypes.c_ulong
    x11.XDefaultRootWindow.argtypes = [ctypes.c_void_p]
    x11.XDefaultScreen.argtypes = [ctypes.c_void_p]
    for name in ("XDisplayWidth", "XDisplayHeight"):
        getattr(x11, name).argtypes = [ctypes.c_void_p, ctypes.c_int]
    x11.XGetImage.restype = ctypes.POINTER(XImage)
    x11.XGetImage.argtypes = [ctypes.c_void_p, ctypes.c_ulong, ctypes.c_int, ctypes.c_int,
        ctypes.c_uint, ctypes.c_uint, ctypes.c_ulong, ctypes.c_int]
    x11.XCloseDisplay.argtypes = [ctypes.c_void_p]

    display = x11.XOpenDisplay(None)
    if not display:
        raise RuntimeError("cannot open the X display (DISPLAY unset or no server)")
    screen = x11.XDefaultScreen(display)
    width, height = x11.XDisplayWidth(display, screen), x11.XDisplayHeight(display, screen)
    all_planes, z_pixmap = (1 << 64) - 1, 2
    image = x11.XGetImage(display, x11.XDefaultRootWindow(display), 0, 0, width, height,
        all_planes, z_pixmap).contents
    if image.bits_per_pixel != 32 or image.red_mask != 0xFF0000 or image.blue_mask != 0xFF:
        raise RuntimeError("unsupported screen format: %d bits per pixel, masks %x %x %x"
            % (image.bits_per_pixel, image.red_mask, image.green_mask, image.blue_mask))
    raw = ctypes.string_at(image.data, image.bytes_per_line * height)
    rows = []
    for y in range(height):
        line = raw[y * image.bytes_per_line:y * image.bytes_per_line + 4 * width]
        rgb = bytearray(3 * width)  # the pixels are B, G, R, unused (little-endian 0xRRGGBB)
        rgb[0::3], rgb[1::3], rgb[2::3] = line[2::4], line[1::4], line[0::4]
        rows.append(bytes(rgb))
    x11.XCloseDisplay(display)
    return width, height, rows


def write_png(path, width, height, rows):
    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data
            + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))
    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)  # 8-bit RGB
    pixels = zlib.compress(b"".join(b"\0" + row for row in rows), 9)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", pixels)
            + chunk(b"IEND", b""))


if __name__ == "__main__":
    if sys.argv[1] == "--check":
        sys.exit(0 if display_answers() else 1)
    width, height, rows = grab()
    write_png(sys.argv[1], width, height, rows)
    print("grab_screen: wrote %s (%d x %d)" % (sys.argv[1], width, height))
