# Truth-free diagnostic: where does stage 5 change the labels? Per initial connected region
# (same initial label, edge-connected), the area whose refined label differs. A region more than
# half relabelled counts as "region relabelled"; the rest of the changed area as "boundary".
import sys, os, math
def read_off(p):
    tok=open(p).read().split()
    i=0
    h=tok[0]
    if h!='OFF': tok=[h[3:]]+tok[1:] if len(h)>3 else tok[1:]
    else: tok=tok[1:]
    nv,nf=int(tok[0]),int(tok[1]); i=3
    V=[(float(tok[i+3*k]),float(tok[i+3*k+1]),float(tok[i+3*k+2])) for k in range(nv)]; i+=3*nv
    F=[]
    for k in range(nf):
        n=int(tok[i]); F.append(tuple(int(t) for t in tok[i+1:i+1+n])); i+=1+n
    return V,F
def area(V,f):
    a,b,c=V[f[0]],V[f[1]],V[f[2]]
    u=[b[j]-a[j] for j in range(3)]; v=[c[j]-a[j] for j in range(3)]
    x=u[1]*v[2]-u[2]*v[1]; y=u[2]*v[0]-u[0]*v[2]; z=u[0]*v[1]-u[1]*v[0]
    return 0.5*math.sqrt(x*x+y*y+z*z)
data,out=sys.argv[1],sys.argv[2]
tot_changed=tot_region=0.0; n=0
for fn in sorted(os.listdir(out)):
    if not fn.endswith('_initial.seg'): continue
    name=fn[:-len('_initial.seg')]
    V,F=read_off(os.path.join(data,name+'.off'))
    ini=[int(x) for x in open(os.path.join(out,fn)).read().split()]
    ref=[int(x) for x in open(os.path.join(out,name+'.seg')).read().split()]
    assert len(ini)==len(F)==len(ref)
    A=[area(V,f) for f in F]; T=sum(A)
    par=list(range(len(F)))
    def find(x):
        while par[x]!=x: par[x]=par[par[x]]; x=par[x]
        return x
    edge={}
    for fi,f in enumerate(F):
        for k in range(3):
            e=tuple(sorted((f[k],f[(k+1)%3])))
            if e in edge:
                g=edge[e]
                if ini[g]==ini[fi]: par[find(g)]=find(fi)
            else: edge[e]=fi
    reg={}
    for fi in range(len(F)):
        r=find(fi); a,c=reg.get(r,(0.0,0.0)); reg[r]=(a+A[fi], c+(A[fi] if ini[fi]!=ref[fi] else 0.0))
    changed=sum(c for a,c in reg.values())/T; region=sum(c for a,c in reg.values() if c>0.5*a)/T
    tot_changed+=changed; tot_region+=region; n+=1
print("%s: changed %.1f%% of the area (region relabelled %.1f, boundary %.1f), %d shapes"%(os.path.basename(data.rstrip('/')),100*tot_changed/n,100*tot_region/n,100*(tot_changed-tot_region)/n,n))
