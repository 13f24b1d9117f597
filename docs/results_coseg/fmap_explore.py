#!/usr/bin/python3
# A diagnostic, not a product feature: pairwise functional maps between the shapes of a labeledDb class
# (cotangent Laplace-Beltrami basis of 60 eigenfunctions, wave kernel signature as the probe functions, the
# Laplacian-commutativity least squares at k = 20, then ZoomOut to k = 60 in steps of 5 on 1000 sampled
# vertices per shape). Judged on the dev half only (docs/RESULTS.md, "Pairwise functional maps on the dev
# half"). Needs Debian's python3-numpy and python3-scipy (run with /usr/bin/python3).
#
#   fmap_explore.py transfer CLASSDIR        ground-truth labels carried over the maps between the first 8 shapes,
#                                            and how much of the source each map's image covers (no truth)
#   fmap_explore.py nearest CLASSDIR         the same with the nearest point in space instead of the maps
#   fmap_explore.py latent CLASSDIR L OUT    consistent latent functions of the map network, k-means into L labels
#   fmap_explore.py vote CLASSDIR RESULT OUT each face the label most of 10 other shapes give it through the maps
#                                            (its own label one vote), from a co-segmentation's RESULT/<name>.seg
# OUT gets <name>.seg files for `partscope-cli eval labels OUT CLASSDIR`. Eigenpairs are cached in $FM_CACHE.
import sys, os, glob, time
import numpy as np, scipy.sparse as sp, scipy.sparse.linalg as sla
from scipy.spatial import cKDTree
from scipy.cluster.vq import kmeans2
from scipy.stats import spearmanr

CACHE = os.environ.get('FM_CACHE', '/tmp/fm/cache')
K, K0, STEP, SAMPLES = 60, 20, 5, 1000

def read_off(p):
    t = open(p).read().split()
    assert t[0] == 'OFF'
    nv, nf = int(t[1]), int(t[2]); i = 4
    V = np.array(t[i:i+3*nv], float).reshape(nv, 3); i += 3*nv
    F = np.array(t[i:i+4*nf], int).reshape(nf, 4)[:, 1:]
    return V, F

def face_areas(V, F):
    return 0.5*np.linalg.norm(np.cross(V[F[:, 1]]-V[F[:, 0]], V[F[:, 2]]-V[F[:, 0]]), axis=1)

def mass(V, F):
    # lumped mass matrix: a third of each face's area at each corner; and the face areas
    fa = face_areas(V, F); m = np.zeros(len(V))
    for a in range(3): np.add.at(m, F[:, a], fa/3)
    return sp.diags(m), fa

def stiffness(V, F):
    # the cotangent Laplacian (positive semi-definite)
    n = len(V); I = []; J = []; W = []
    for a in range(3):
        b, c = (a+1) % 3, (a+2) % 3
        u = V[F[:, b]] - V[F[:, a]]; w = V[F[:, c]] - V[F[:, a]]
        cr = np.linalg.norm(np.cross(u, w), axis=1); cot = (u*w).sum(1) / np.maximum(cr, 1e-12)
        I += [F[:, b], F[:, c]]; J += [F[:, c], F[:, b]]; W += [0.5*cot, 0.5*cot]
    I = np.concatenate(I); J = np.concatenate(J); W = np.concatenate(W)
    A = sp.coo_matrix((W, (I, J)), (n, n)).tocsr()
    return sp.diags(np.asarray(A.sum(1)).ravel()) - A

def load(path, K):
    cp = CACHE + '/' + path.replace('/', '_') + f'_{K}.npz'
    if os.path.exists(cp):
        z = np.load(cp); V, F = z['V'], z['F']; M, fa = mass(V, F)
        return dict(V=V, F=F, M=M, fa=fa, evals=z['evals'], evecs=z['evecs'])
    s = load_raw(path, K); os.makedirs(CACHE, exist_ok=True)
    np.savez(cp, V=s['V'], F=s['F'], evals=s['evals'], evecs=s['evecs']); return s

def load_raw(path, K):
    V, F = read_off(path)
    V = (V - V.mean(0)) / np.sqrt(face_areas(V, F).sum())
    M, fa = mass(V, F)
    evals, evecs = sla.eigsh(stiffness(V, F), k=K, M=M, sigma=-1e-4)
    o = np.argsort(evals); evals, evecs = np.maximum(evals[o], 0), evecs[:, o]
    return dict(V=V, F=F, M=M, fa=fa, evals=evals, evecs=evecs)

def wks(ev, phi, ne=100):
    le = np.log(np.maximum(ev[1:], 1e-8)); e = np.linspace(le[0], le[-1], ne); s = 7*(e[1]-e[0])
    w = np.exp(-(e[None, :] - le[:, None])**2 / (2*s*s))  # K-1 x ne
    D = (phi[:, 1:]**2) @ w / w.sum(0)[None, :]
    return D / np.sqrt((D**2).sum(0))[None, :]

def fmap_from_desc(Si, Sj, k, alpha=1e-3):
    Pi, Pj = Si['evecs'][:, :k], Sj['evecs'][:, :k]
    Ai = Pi.T @ (Si['M'] @ Si['D']); Aj = Pj.T @ (Sj['M'] @ Sj['D'])
    li, lj = Si['evals'][:k], Sj['evals'][:k]
    C = np.zeros((k, k)); G = Ai @ Ai.T
    for r in range(k):
        C[r] = np.linalg.solve(G + alpha*np.diag((li - lj[r])**2), Ai @ Aj[r])
    return C

def p2p(Si, Sj, C):
    k = C.shape[0]
    tree = cKDTree(Si['evecs'][Si['samp'], :k] @ C.T)
    return Si['samp'][tree.query(Sj['evecs'][Sj['samp'], :k])[1]]

def zoomout(Si, Sj, C, kmax, step):
    k = C.shape[0]
    sj = Sj['samp']; w = Sj['M'].diagonal()[sj]; w = w / w.sum()
    while k < kmax:
        pi = p2p(Si, Sj, C); k = min(k+step, kmax)
        C = Sj['evecs'][sj, :k].T @ (w[:, None] * Si['evecs'][pi, :k])
    return C

LABEL_IDS = {}  # one id per part name over all files: each file lists its parts in its own order
def read_gt(path, nf):
    # a labeledDb _labels.txt: a part name, then the 1-based faces of that part, per pair of lines
    lab = -np.ones(nf, int); t = open(path).read().split('\n'); i = 0
    while i < len(t):
        if t[i].strip() == '': i += 1; continue
        idx = np.array(t[i+1].split(), int) - 1; lab[idx] = LABEL_IDS.setdefault(t[i].strip(), len(LABEL_IDS)); i += 2
    return lab


def shapes(d, first=None):
    files = sorted(glob.glob(d + '/*.off'), key=lambda p: int(os.path.basename(p)[:-4]))[:first]
    S = []
    for f in files:
        s = load(f, K); s['D'] = wks(s['evals'], s['evecs']); s['name'] = os.path.basename(f)[:-4]
        s['samp'] = np.random.RandomState(1).choice(len(s['V']), min(SAMPLES, len(s['V'])), replace=False)
        s['path'] = f; S.append(s)
    return S

def fmap(Si, Sj):
    C = fmap_from_desc(Si, Sj, K0)
    return zoomout(Si, Sj, C, K, STEP)

def vertex_truth(s):
    lab = read_gt(s['path'][:-4] + '_labels.txt', len(s['F']))
    vl = -np.ones(len(s['V']), int)
    for a in range(3): vl[s['F'][:, a]] = lab
    return vl

def transfer(d, spatial):
    S = shapes(d, 8); acc = []; cover = []
    for s in S: s['vl'] = vertex_truth(s)
    for i in range(len(S)):
        for j in range(len(S)):
            if i == j: continue
            if spatial: pi = cKDTree(S[i]['V']).query(S[j]['V'])[1]
            else: pi = cKDTree(S[i]['evecs'] @ fmap(S[i], S[j]).T).query(S[j]['evecs'])[1]
            w = S[j]['M'].diagonal(); acc.append((w * (S[i]['vl'][pi] == S[j]['vl'])).sum() / w.sum())
            # a truth-free check of the map: the share of the source's area its image covers (a bijection covers all)
            wi = S[i]['M'].diagonal(); hit = np.zeros(len(wi), bool); hit[pi] = True; cover.append(wi[hit].sum() / wi.sum())
    print(f"{d}: {'nearest point' if spatial else 'functional map'}: area-weighted vertex accuracy "
          f"mean {100*np.mean(acc):.1f}%, median {100*np.median(acc):.1f}% over {len(acc)} ordered pairs; "
          f"source area covered mean {100*np.mean(cover):.1f}%, Spearman(cover, accuracy) over the pairs "
          f"{spearmanr(cover, acc)[0]:+.2f}")

def write(out, S, labs):
    os.makedirs(out, exist_ok=True)
    for s, l in zip(S, labs):
        with open(f"{out}/{s['name']}.seg", 'w') as fh: fh.write('\n'.join(map(str, l)) + '\n')

def latent(d, L, out, m=20):
    S = shapes(d); n = len(S); W = np.zeros((n*K, n*K))
    for i in range(n):
        for j in range(n):
            if i == j: continue
            C = fmap(S[i], S[j])
            W[i*K:(i+1)*K, i*K:(i+1)*K] += C.T @ C + np.eye(K)
            W[j*K:(j+1)*K, i*K:(i+1)*K] -= C
            W[i*K:(i+1)*K, j*K:(j+1)*K] -= C.T
    ev, Y = np.linalg.eigh(W); Y = Y[:, :m]
    print('smallest eigenvalues of the network matrix', ev[:m+1].round(3))
    feats = [(s['evecs'] @ Y[i*K:(i+1)*K])[s['F']].mean(1) for i, s in enumerate(S)]
    X = np.vstack(feats); X = X / X.std(0)[None, :]; best = None
    for r in range(10):
        c, lab = kmeans2(X, L, minit='++', seed=r+1); e = ((X - c[lab])**2).sum()
        if best is None or e < best[0]: best = (e, lab)
    labs, o = [], 0
    for f in feats: labs.append(best[1][o:o+len(f)]); o += len(f)
    write(out, S, labs)

def vote(d, result, out, nvote=10, kq=30):
    S = shapes(d); n = len(S); rng = np.random.RandomState(7)
    for s in S: s['lab'] = np.loadtxt(f"{result}/{s['name']}.seg", int); s['fe'] = s['evecs'][:, :kq][s['F']].mean(1)
    L = max(s['lab'].max() for s in S) + 1; labs = []
    for j in range(n):
        others = rng.choice([i for i in range(n) if i != j], min(nvote, n-1), replace=False)
        V = np.zeros((len(S[j]['F']), L)); V[np.arange(len(V)), S[j]['lab']] += 1
        for i in others:
            pi = cKDTree(S[i]['fe'] @ fmap(S[i], S[j])[:kq, :kq].T).query(S[j]['fe'])[1]
            V[np.arange(len(V)), S[i]['lab'][pi]] += 1
        labs.append(V.argmax(1))
    write(out, S, labs)

if __name__ == '__main__':
    cmd = sys.argv[1]; t0 = time.time()
    if cmd in ('transfer', 'nearest'): transfer(sys.argv[2], cmd == 'nearest')
    elif cmd == 'latent': latent(sys.argv[2], int(sys.argv[3]), sys.argv[4])
    elif cmd == 'vote': vote(sys.argv[2], sys.argv[3], sys.argv[4])
    else: sys.exit('usage: see the header of ' + sys.argv[0])
    print(f'{time.time() - t0:.0f} s', file=sys.stderr)
