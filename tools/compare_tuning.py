#!/usr/bin/env python3
"""Compare two runs of the damper-tuning study point by point (docs/model.md §2.2).

Usage: python3 tools/compare_tuning.py A/results.json B/results.json
Prints, per pad stiffness, the four best tunings of each by the mean peak growth rate with
the paired (same seed) reduction against the undamped baseline and its 95 % interval, then
the reduction of every tuning.
"""
import json,sys
def load(p):
    r=json.load(open(p))
    cols=[c[0] for c in r['columns']]
    i=cols.index('peak_growth_per_pass')
    out={}
    for row in r['rows']:
        if row['baseline']: continue
        t,pads=row['values']
        m=row['metrics'][i]
        out.setdefault(pads,[]).append((t,m['stat']['mean'],m['paired']['mean'],m['paired']['interval'],m['paired']['called'],row['track']['decay_rate_500_2000_db_per_m']))
    return out
a=load(sys.argv[1]); b=load(sys.argv[2])
for pads in a:
    for name,d in (("point",a[pads]),("clip",b[pads])):
        d2=sorted(d,key=lambda x:x[1])
        base=d2[0][1]-d2[0][2]
        print(pads,name,"baseline %.3g"%base, "best:", ", ".join(f"{t:.0f} Hz {100*diff/base:+.1f}% [{100*iv[0]/base:+.1f},{100*iv[1]/base:+.1f}]" for t,m,diff,iv,c,dec in d2[:4]))
        print("   all (tuning: reduction %):", " ".join(f"{t:.0f}:{-100*diff/base:.0f}" for t,m,diff,iv,c,dec in sorted(d,key=lambda x:x[0])))
