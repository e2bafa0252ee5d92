"""Regenerates UbuntuLight-nodrift.ttf, the playground's only text font, from egui's copy of
Ubuntu Light: the characters the playground shows (ASCII, Greek letters, punctuation,
maths), without TrueType hinting (egui's autohinter takes over). It is 39 KB instead
of 362 KB: the full font alone was a tenth of the playground's gzip size budget.

The Ubuntu Font Licence (UFL.txt, next to this file) asks a modified version that is not
substantially changed to keep the name and append "derivative X": the name table says so.

    python3 -m pip install fonttools==4.68.0
    python3 crates/nodrift-playground/fonts/subset.py path/to/epaint_default_fonts-0.37.0/fonts/Ubuntu-Light.ttf
"""

import pathlib
import sys

from fontTools import subset
from fontTools.ttLib import TTFont

# ASCII, the Latin-1 symbols (no accented letters: the playground shows none and its inputs
# take numbers), x and division signs, Greek letters, general punctuation, super/subscripts,
# mathematical operators, geometric shapes (egui's replacement glyph) and U+FFFD. Ubuntu has
# no arrows: `src/fonts.rs` tests that the source only uses characters the font has.
UNICODES = (
    "U+0020-007E,U+00A0-00BF,U+00D7,U+00F7,U+0391-03C9,U+2000-206F,U+2070-209F,"
    "U+2200-22FF,U+25A0-25FF,U+FFFD"
)
NAME = "Ubuntu Light derivative nodrift"


def main(source: str) -> None:
    out = pathlib.Path(__file__).with_name("UbuntuLight-nodrift.ttf")
    options = subset.Options()
    # Only the OpenType features a shaper applies by default (kerning, ligatures): the others
    # (fractions, old-style figures, ...) are never requested by egui.
    options.layout_features = ["kern", "liga"]
    options.hinting = False
    options.name_IDs = ["*"]
    font = TTFont(source)
    subsetter = subset.Subsetter(options)
    subsetter.populate(unicodes=subset.parse_unicodes(UNICODES))
    subsetter.subset(font)
    names = font["name"]
    for record in names.names:
        if record.nameID in (1, 4, 16):
            record.string = NAME
        elif record.nameID in (3, 6):
            record.string = NAME.replace(" ", "")
    font.save(out)
    print(f"{out}: {out.stat().st_size} bytes")


if __name__ == "__main__":
    main(sys.argv[1])
