"""Reading CalculiX results: the frequencies of a ccx .dat file. Shared by bench/peer_bench.py
and tests/study/export_peer_test.py (which puts bench/ on its sys.path)."""


def dat_frequencies(dat):
    """The CYCLES/TIME column (Hz) of the .dat file's E I G E N V A L U E   O U T P U T table."""
    with open(dat) as f:
        block = f.read().split("E I G E N V A L U E   O U T P U T")[1]
    freqs = []
    for line in block.splitlines():
        cols = line.split()
        if len(cols) in (4, 5) and cols[0].isdigit():  # ccx 2.20 adds an imaginary part
            freqs.append(float(cols[3]))
        elif freqs:
            break
    return freqs
