#!/usr/bin/env python3
# Independent check of docs/recon.md section 1 (Mozart), sharing no code with recon/: renders the
# true depth with the reflectance map of method.md (+depth and -depth) and runs the Tsai-Shah
# update (Jacobi order, 1 and 2 iterations; one raster-order Gauss-Seidel sweep), printing the
# correlations on the bust. Pure Python (about a minute). Needs oiiotool.
# Run: scripts/mozart_sfs_check.py [SHARED_DATA] [image ...]
import math, os, subprocess, sys, tempfile
SHARED = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), '../../shared/data')
M = os.path.join(SHARED, 'sfs/mozart/')
D = tempfile.mkdtemp() + '/'
def dump(path):
    out = subprocess.run(['oiiotool', '--dumpdata', path], capture_output=True, text=True, check=True).stdout
    return [float(l.split(':')[1].split()[0]) for l in out.splitlines() if 'Pixel' in l]
def pgm(fn):
    b=open(fn,'rb').read()
    parts=b.split(maxsplit=4); w,h,mx=int(parts[1]),int(parts[2]),int(parts[3]); data=parts[4]
    if mx>255: return w,h,[ (data[2*i]<<8|data[2*i+1]) for i in range(w*h)], mx
    return w,h,list(data[:w*h]),mx
dep=dump(M+'depth.exr'); w=h=256
lights={}
for l in open(M+'lights.txt'):
    if l.startswith('#'): continue
    n,a,b,c=l.split(); lights[n[:-4]]=(float(a),float(b),float(c))
def corr(a,b,mask=None):
    idx=[i for i in range(len(a)) if mask is None or mask[i]]
    ma=sum(a[i] for i in idx)/len(idx); mb=sum(b[i] for i in idx)/len(idx)
    sab=sum((a[i]-ma)*(b[i]-mb) for i in idx); saa=sum((a[i]-ma)**2 for i in idx); sbb=sum((b[i]-mb)**2 for i in idx)
    return sab/math.sqrt(saa*sbb)
bust=[d>0 for d in dep]
def R(p,q,ps,qs): return max(0.0,(1+p*ps+q*qs)/(math.sqrt(1+p*p+q*q)*math.sqrt(1+ps*ps+qs*qs)))
def render(Z,ps,qs,sign=1):
    out=[0.0]*(w*h)
    for y in range(h):
        for x in range(w):
            if x==0 or y==0: p=q=0
            else: p=sign*(Z[y*w+x]-Z[y*w+x-1]); q=sign*(Z[y*w+x]-Z[(y-1)*w+x])
            out[y*w+x]=R(p,q,ps,qs)
    return out
def tsai(E,ps,qs,iters,gs=False):
    Z=[0.0]*(w*h); S=[0.01]*(w*h); Wn=1e-8; PQs=math.sqrt(1+ps*ps+qs*qs)
    for it in range(iters):
        Zo=Z if gs else Z[:]
        Zn=Z if gs else [0.0]*(w*h)
        for y in range(h):
            for x in range(w):
                i=y*w+x
                if x==0 or y==0: p=q=0.0
                else: p=Zo[i]-Zo[i-1]; q=Zo[i]-Zo[i-w]
                pq=1+p*p+q*q; sp=math.sqrt(pq)
                f=E[i]-max(0.0,(1+p*ps+q*qs)/(sp*PQs))
                df=-((ps+qs)/(sp*PQs)-(p+q)*(1+p*ps+q*qs)/(pq*sp*PQs))
                K=S[i]*df/(Wn+S[i]*df*df); S[i]=S[i]*Wn/(Wn+S[i]*df*df)
                Zn[i]=Zo[i]+K*(-f)
        Z=Zn
    return Z
which=sys.argv[2:] or list(lights)
for n in which:
    Sx,Sy,Sz=lights[n]
    if Sx==0 and Sy==0: Sx=Sy=0.01
    ps,qs=Sx/Sz,Sy/Sz
    E=[e/255 for e in dump(M+n+'.png')]
    r_plus=corr(render(dep,ps,qs),E,bust); r_minus=corr(render(dep,ps,qs,-1),E,bust)
    rE=corr(E,dep,bust)
    res=[]
    for it in (1,2):
        Z=tsai(E,ps,qs,it); res.append(corr(Z,dep,bust))
    Zg=tsai(E,ps,qs,1,gs=True); rg=corr(Zg,dep,bust)
    print(f"{n} ps={ps:+.3f} qs={qs:+.3f} render(+depth) r={r_plus:.3f} render(-depth) r={r_minus:.3f} r(E,depth)={rE:+.3f} jacobi1 {res[0]:+.3f} jacobi2 {res[1]:+.3f} raster-GS1 {rg:+.3f}",flush=True)
