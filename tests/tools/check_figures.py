"""check_figures.py DIR NAME...: DIR/NAME.png is a non-empty PNG, DIR/NAME.svg an SVG."""
import os
import sys
import xml.etree.ElementTree as ET

folder, names = sys.argv[1], sys.argv[2:]
for name in names:
    png, svg = (os.path.join(folder, f"{name}.{ext}") for ext in ("png", "svg"))
    with open(png, "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n", f"{png}: not a PNG"
    assert os.path.getsize(png) > 1000, f"{png}: suspiciously small"
    assert ET.parse(svg).getroot().tag.endswith("svg"), f"{svg}: not an SVG"
    print(f"ok {png} ({os.path.getsize(png)} bytes), {svg}")
