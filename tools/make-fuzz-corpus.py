#!/usr/bin/env python3
"""Writes the seed corpora of the fuzz targets into tests/fuzz/corpus/<target>/: small files of
every form each reader takes (made here, so the repository holds nothing of anyone else's).
OM and MS3D seeds are made by marionette-cli convert/rig from the OBJ seeds:
    tools/make-fuzz-corpus.py [build/release/cli/marionette-cli]"""
import json, os, struct, subprocess, sys

root = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'tests', 'fuzz', 'corpus')

def put(target, name, data):
    d = os.path.join(root, target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), 'wb') as f:
        f.write(data.encode() if isinstance(data, str) else data)

# A small grid (3 x 2 quads) with a bump: positions, uvs, normals.
def grid(nx=3, ny=2):
    pts = [(x * 0.5, y * 0.5, 0.1 * ((x + y) % 2)) for y in range(ny + 1) for x in range(nx + 1)]
    quads = [(y * (nx + 1) + x, y * (nx + 1) + x + 1, (y + 1) * (nx + 1) + x + 1, (y + 1) * (nx + 1) + x)
             for y in range(ny) for x in range(nx)]
    return pts, quads

pts, quads = grid()
tris = [t for q in quads for t in ((q[0], q[1], q[2]), (q[0], q[2], q[3]))]

# OBJ
obj = ['# seed', 'mtllib seed.mtl', 'o sheet']
obj += ['v %g %g %g' % p for p in pts]
obj += ['vt %g %g' % (p[0], p[1]) for p in pts]
obj += ['vn 0 0 1']
obj += ['g front', 'usemtl skin', 's 1']
obj += ['f ' + ' '.join('%d/%d/1' % (i + 1, i + 1) for i in q) for q in quads[:3]]
obj += ['g back', 'usemtl cloth']
obj += ['f ' + ' '.join('%d//1' % (i + 1) for i in q) for q in quads[3:5]]
obj += ['f -1 -2 -3', 'f 1 2 3 4 5', 'l 1 2', 'p 3']
put('obj', 'groups.obj', '\n'.join(obj) + '\n')
put('obj', 'triangle.obj', 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n')
put('obj', 'concave.obj', 'v 2 0 0\nv 4 0 0\nv 4 2 0\nv 3 0.5 0\nv 2 2 0\nf 5 1 2 3 4\n')
put('obj', 'crlf.obj', 'v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nvt 0 0\r\nf 1/1 2/1 3/1\r\n')

# OFF
off = ['OFF', '%d %d 0' % (len(pts), len(quads))] + ['%g %g %g' % p for p in pts]
off += ['4 %d %d %d %d' % q for q in quads]
put('off', 'grid.off', '\n'.join(off) + '\n')
put('off', 'triangle.off', 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n')
put('off', 'normals.noff', '')  # placeholder removed below
os.remove(os.path.join(root, 'off', 'normals.noff'))
put('off', 'normals.off', 'NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n')
put('off', 'colours.off', 'COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n3 0 1 2\n')

# PLY ascii and binary
def ply_header(fmt, extra=''):
    return ('ply\nformat %s 1.0\ncomment seed\nelement vertex %d\nproperty float x\nproperty float y\n'
            'property float z\nproperty float nx\nproperty float ny\nproperty float nz\n'
            'property float u\nproperty float v\n%selement face %d\nproperty list uchar int vertex_indices\n'
            'end_header\n' % (fmt, len(pts), extra, len(quads)))
ascii = ply_header('ascii') + ''.join('%g %g %g 0 0 1 %g %g\n' % (p + (p[0], p[1])) for p in pts)
ascii += ''.join('4 %d %d %d %d\n' % q for q in quads)
put('ply_ascii', 'grid.ply', ascii)
put('ply_ascii', 'triangle.ply', 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n'
    'property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n'
    '0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n')
for fmt, e in (('binary_little_endian', '<'), ('binary_big_endian', '>')):
    b = ply_header(fmt).encode()
    for p in pts:
        b += struct.pack(e + '8f', p[0], p[1], p[2], 0, 0, 1, p[0], p[1])
    for q in quads:
        b += struct.pack(e + 'B4i', 4, *q)
    put('ply_binary', 'grid_%s.ply' % fmt.split('_')[1], b)

# STL ascii and binary
def normal(t):
    return (0.0, 0.0, 1.0)
stl = ['solid seed']
for t in tris:
    stl += ['  facet normal %g %g %g' % normal(t), '    outer loop']
    stl += ['      vertex %g %g %g' % pts[i] for i in t]
    stl += ['    endloop', '  endfacet']
stl += ['endsolid seed']
put('stl_ascii', 'grid.stl', '\n'.join(stl) + '\n')
put('stl_ascii', 'upper.stl', 'SOLID X\nFACET NORMAL 0 0 1\nOUTER LOOP\nVERTEX 0 0 0\nVERTEX 1 0 0\n'
    'VERTEX 0 1 0\nENDLOOP\nENDFACET\nENDSOLID X\n')
b = b'seed binary stl'.ljust(80, b' ') + struct.pack('<I', len(tris))
for t in tris:
    b += struct.pack('<3f', *normal(t))
    for i in t:
        b += struct.pack('<3f', *pts[i])
    b += b'\0\0'
put('stl_binary', 'grid.stl', b)

# JSON: skeleton, pose, DH
put('json', 'skeleton.json', json.dumps({'joints': [
    {'name': 'a', 'parent': None, 'offset': [0, 1, 0]},
    {'name': 'b', 'parent': 'a', 'offset': [0, 0.5, 0], 'type': 'hinge', 'axis': [1, 0, 0],
     'limits_deg': {'x': [0, 130]}},
    {'name': 'c', 'parent': 'b', 'rest_rotation_deg': [0, 90, 0], 'type': 'ball',
     'limits_deg': {'x': [-45, 45], 'y': [-10, 10], 'z': [0, 0]}}]}))
put('json', 'pose.json', json.dumps({'angles_deg': {'a': [10, 20, 30], 'b': 45}}))
put('json', 'dh.json', json.dumps({'links': [
    {'theta_deg': 0, 'd': 0.1, 'a': 0.5, 'alpha_deg': 90, 'type': 'revolute', 'q': 30},
    {'theta_deg': 90, 'd': 0, 'a': 0.3, 'alpha_deg': 0, 'type': 'prismatic', 'q': 0.2}]}))

# The Marionette block in a model comment (ms3d-projects.md)
block = {'format': 'marionette', 'version': 1, 'template': 'loa1', 'hanim_frame': True,
         'units_per_metre': 1, 'joints': [
             {'name': 'l_knee', 'hanim': 'l_knee', 'type': 'hinge', 'axis': [1, 0, 0],
              'limits_rad': [[0, 2.2689], [-6.28, 6.28], [-6.28, 6.28]], 'pose_rad': [0.5, 0, 0],
              'offset': [0.1, -0.4, 0.03], 'rest_rotation_rad': [0, 0, 0]}],
         'reference_images': [{'id': 1, 'view': 'front', 'name': 'f.png', 'centre': [0, 0.9],
                               'width': 1.8, 'opacity': 0.5, 'visible': True, 'locked': False,
                               'data': 'iVBORw0KGgo='}]}
put('marionetteblock', 'block.txt', 'the user\'s comment\n-----BEGIN MARIONETTE PROJECT DATA v1-----\n'
    + json.dumps(block, separators=(',', ':')) + '\n-----END MARIONETTE PROJECT DATA-----\n')
put('marionetteblock', 'plain.txt', 'just a comment\n')

# OM and MS3D through marionette-cli
cli = sys.argv[1] if len(sys.argv) > 1 else 'build/release/cli/marionette-cli'
if os.path.exists(cli):
    objs = os.path.join(root, 'obj')
    for src, out in (('groups.obj', 'grid.om'), ('concave.obj', 'concave.om')):
        subprocess.run([cli, 'convert', os.path.join(objs, src), os.path.join(root, 'om', out)],
                       check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    subprocess.run([cli, 'convert', os.path.join(objs, 'groups.obj'),
                    os.path.join(root, 'ms3ddocument', 'grid.ms3d')], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    subprocess.run([cli, 'rig', os.path.join(objs, 'groups.obj'),
                    os.path.join(root, 'ms3ddocument', 'rigged.ms3d'), '--template', 'loa1'],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    subprocess.run([cli, 'convert', '--compatible', os.path.join(root, 'ms3ddocument', 'rigged.ms3d'),
                    os.path.join(root, 'ms3ddocument', 'rigged_compatible.ms3d')], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    for f in os.listdir(os.path.join(root, 'ms3ddocument')):
        put('ms3dreader', f, open(os.path.join(root, 'ms3ddocument', f), 'rb').read())
else:
    print('no %s: OM and MS3D seeds not made' % cli, file=sys.stderr)
