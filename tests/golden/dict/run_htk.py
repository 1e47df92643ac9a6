import os, shutil, subprocess, sys, tempfile
top = sys.argv[1]  # e.g. /work/tmp/hdg/dict
env = dict(os.environ, PATH='/work/htk-build/bin:' + os.environ['PATH'])
out = os.path.join(top, 'htk'); shutil.rmtree(out, ignore_errors=True); os.makedirs(out)
def fresh():
    d = tempfile.mkdtemp(dir='/work/tmp/hdg')
    shutil.copytree(os.path.join(top, 'in'), d, dirs_exist_ok=True)
    return d
for line in open(os.path.join(top, 'commands.txt')):
    if line.startswith('#') or not line.strip(): continue
    name, rest = line.split(':', 1)
    cmd, files = rest.split('|')
    d = fresh()
    r = subprocess.run(cmd.strip(), shell=True, cwd=d, env=env, capture_output=True, text=True)
    od = os.path.join(out, name); os.makedirs(od)
    open(os.path.join(od, 'stdout'), 'w').write(r.stdout)
    assert r.returncode == 0, (name, r.stderr)
    for f in files.split():
        shutil.copy(os.path.join(d, f), os.path.join(od, f))
    shutil.rmtree(d)
ef = os.path.join(top, 'errors.txt')
if os.path.exists(ef):
    os.makedirs(os.path.join(out, 'errors'))
    for line in open(ef):
        if line.startswith('#') or not line.strip(): continue
        name, rest = line.split(':', 1)
        setup, cmd = rest.split(';;')
        d = fresh()
        subprocess.run(setup.strip(), shell=True, cwd=d, env=env)
        r = subprocess.run(cmd.strip(), shell=True, cwd=d, env=env, capture_output=True, text=True)
        open(os.path.join(out, 'errors', name + '.err'), 'w').write('%d\n%s' % (r.returncode, r.stderr))
        shutil.rmtree(d)
