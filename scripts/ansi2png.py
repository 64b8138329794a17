#!/usr/bin/env python3
"""ansi2png.py CAPTURE.txt OUT.png: render a `tmux capture-pane -p -e` capture
(SGR colours, bold, dim, reverse) on a fixed cell grid with ImageMagick (MVG).
Each character is placed in its own cell, so braille (U+2800..) drawn from
DejaVu Sans and everything else from DejaVu Sans Mono line up as in a terminal."""
import re, subprocess, sys, unicodedata

CW, CH, FS = 10, 20, 16
PAL = ['#1e1e1e', '#e05561', '#8cc265', '#d18f52', '#4aa5f0', '#c162de', '#42b3c2', '#d7dae0']
BRIGHT = ['#5c6370', '#ff616e', '#a5e075', '#f0a45d', '#4dc4ff', '#de73ff', '#4cd1e0', '#ffffff']
FG, BG = '#d7dae0', '#1e1e1e'

def parse(text):
    rows = []
    for line in text.split('\n'):
        cells, st = [], dict(fg=None, bg=None, bold=False, dim=False, rev=False)
        i = 0
        while i < len(line):
            m = re.match(r'\x1b\[([0-9;]*)m', line[i:])
            if m:
                codes = [int(c) if c else 0 for c in m.group(1).split(';')]
                j = 0
                while j < len(codes):
                    c = codes[j]
                    if c == 0: st = dict(fg=None, bg=None, bold=False, dim=False, rev=False)
                    elif c == 1: st['bold'] = True
                    elif c == 2: st['dim'] = True
                    elif c == 22: st['bold'] = st['dim'] = False
                    elif c == 7: st['rev'] = True
                    elif c == 27: st['rev'] = False
                    elif 30 <= c <= 37: st['fg'] = c - 30
                    elif c == 39: st['fg'] = None
                    elif 40 <= c <= 47: st['bg'] = c - 40
                    elif c == 49: st['bg'] = None
                    elif 90 <= c <= 97: st['fg'] = c - 90 + 8
                    elif c in (38, 48) and j + 2 < len(codes) and codes[j+1] == 5:
                        st['fg' if c == 38 else 'bg'] = codes[j+2]; j += 2
                    j += 1
                i += len(m.group(0)); continue
            if line[i] == '\x1b':
                m = re.match(r'\x1b[^a-zA-Z]*[a-zA-Z]', line[i:]); i += len(m.group(0)) if m else 1; continue
            cells.append((line[i], dict(st)))
            if unicodedata.east_asian_width(line[i]) in 'WF': cells.append(('', dict(st)))
            i += 1
        rows.append(cells)
    while rows and not rows[-1]: rows.pop()
    return rows

def colour(idx, default):
    if idx is None: return default
    if idx < 8: return PAL[idx]
    if idx < 16: return BRIGHT[idx - 8]
    return default

def mix(a, b, t):
    a = [int(a[k:k+2], 16) for k in (1, 3, 5)]; b = [int(b[k:k+2], 16) for k in (1, 3, 5)]
    return '#%02x%02x%02x' % tuple(int(x + (y - x) * t) for x, y in zip(a, b))

def main(src, out, cols=None):
    rows = parse(open(src, encoding='utf-8').read())
    W = cols or max(len(r) for r in rows)
    H = len(rows)
    mvg = ['viewbox 0 0 %d %d' % (W * CW + 16, H * CH + 16),
           'fill "%s" rectangle 0,0 %d,%d' % (BG, W * CW + 16, H * CH + 16),
           'font-size %d' % FS, 'text-antialias 1']
    for y, r in enumerate(rows):
        for x, (ch, st) in enumerate(r):
            fg = colour(st['fg'], FG); bg = colour(st['bg'], BG)
            if st['bold'] and st['fg'] is not None and st['fg'] < 8: fg = BRIGHT[st['fg']]
            if st['rev']: fg, bg = bg, fg
            if st['dim']: fg = mix(fg, BG, 0.45)
            px, py = 8 + x * CW, 8 + y * CH
            if bg != BG:
                mvg.append('fill "%s" rectangle %d,%d %d,%d' % (bg, px, py, px + CW - 1, py + CH - 1))
            if not ch or ch == ' ': continue
            o = ord(ch)
            if 0x2800 <= o <= 0x28ff:
                # braille: the dots themselves, as a terminal font draws them
                bits = o - 0x2800
                pos = [(0,0),(0,1),(0,2),(1,0),(1,1),(1,2),(0,3),(1,3)]
                for b, (dx, dy) in enumerate(pos):
                    if bits >> b & 1:
                        cx, cy = px + 2.5 + dx * 5, py + 2.5 + dy * 5
                        mvg.append('fill "%s" circle %.1f,%.1f %.1f,%.1f' % (fg, cx, cy, cx + 1.6, cy))
                continue
            font = 'DejaVu-Sans-Mono-Bold' if st['bold'] else 'DejaVu-Sans-Mono'
            t = ch.replace('\\', '\\\\').replace('"', '\\"')
            mvg.append('font "%s" fill "%s" text %d,%d "%s"' % (font, fg, px, py + 15, t))
    open(out + '.mvg', 'w', encoding='utf-8').write('\n'.join(mvg) + '\n')
    subprocess.check_call(['convert', 'mvg:' + out + '.mvg', out])

if __name__ == '__main__':
    main(sys.argv[1], sys.argv[2])
