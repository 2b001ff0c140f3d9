# The per-pixel luminance (Rec. 709) of an `oiiotool --dumpdata` listing ("Pixel (x, y): R G B
# ..." a line), for the bench scripts' error figures (adaptive_rmse.sh, time_to_quality.sh,
# manifold_bench.sh).
def luminance(path):
    out = []
    for line in open(path):
        if "Pixel (" in line:
            v = line.split(":", 1)[1].split()
            out.append(0.2126 * float(v[0]) + 0.7152 * float(v[1]) + 0.0722 * float(v[2]))
    return out
