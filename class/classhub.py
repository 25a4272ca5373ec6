"""The pieces of ``./suite hub`` that are code, not settings: the roster, the authenticator,
the spawner. ``jupyterhub_config.py`` beside this file wires them up.

Roster file (``--roster=FILE``): one student per line, ``#`` starts a comment, blank lines are
ignored; a line ``name instructor`` marks an instructor (a JupyterHub admin). Names are
lower-case letters, digits, ``_`` and ``-``, starting with a letter, at most 20 characters
(they become Unix user names, see :class:`StudentSpawner`)::

    # EM 301, autumn term
    ada instructor
    alice
    bob

Isolation: every student is a separate Unix user (``vib-<name>`` by default; the prefix keeps a
roster name such as ``root`` or ``daemon`` from ever mapping onto a system account), with a home
of mode 0700, and the single-user server and its kernels run under that user id. Unix
permissions are the isolation the kernel itself enforces on every file access (a kernel may run
any code, so isolation inside one user id would be none). The hub must run as root to switch
user ids; ``useradd`` creates the user at the first start.

Memory limit: each student's server and kernels run in their own memory cgroup
``vibelib-hub/<user>`` limited to ``Spawner.mem_limit`` with swap off, so a runaway kernel is
killed by the kernel's OOM killer without touching anybody else (:func:`memory_cgroup`). With
cgroup v2 (``/sys/fs/cgroup`` writable) that is ``memory.max``; on a cgroup v1 machine (this
suite's own test machines) ``memory.limit_in_bytes`` and ``memory.memsw.limit_in_bytes``, in a
group under the hub's own memory cgroup. Where neither can be written (a container without
delegation) the limit is not enforced and the hub log says so at each start.
"""

import asyncio
import os
import pathlib
import pwd
import re
import shutil
import subprocess

from firstuseauthenticator import FirstUseAuthenticator
from jupyterhub.spawner import LocalProcessSpawner, set_user_setuid
from traitlets import Unicode

NAME = re.compile(r"[a-z][a-z0-9_-]{0,19}")
ROLES = ("student", "instructor")


def read_roster(path):
    """Students and instructors of a roster file.

    Parameters
    ----------
    path : str or path-like
        The roster: one ``name`` or ``name instructor`` per line; ``#`` comments.

    Returns
    -------
    (set of str, set of str)
        Every name allowed to log in, and the instructors among them (admins).
    """
    allowed, instructors = set(), set()
    text = pathlib.Path(path).read_text(encoding="utf-8")
    for number, line in enumerate(text.splitlines(), start=1):
        words = line.split("#", 1)[0].split()
        if not words:
            continue
        name, role = words[0], (words[1] if len(words) > 1 else "student")
        if len(words) > 2 or role not in ROLES:
            raise ValueError(f"roster {path}, line {number}: expected 'name' or "
                             f"'name instructor', got {line.strip()!r}")
        if not NAME.fullmatch(name):
            raise ValueError(f"roster {path}, line {number}: name {name!r} must be lower-case "
                             "letters, digits, '_' or '-', start with a letter and have at "
                             "most 20 characters")
        if name in allowed:
            raise ValueError(f"roster {path}, line {number}: {name!r} is listed twice")
        allowed.add(name)
        if role == "instructor":
            instructors.add(name)
    if not allowed:
        raise ValueError(f"roster {path} names nobody")
    return allowed, instructors


def closed_parent(path):
    """The first directory above ``path`` (as given, then with symlinks resolved) that other
    users cannot enter (no execute bit for others), or None when an unprivileged user can
    reach it.

    Parameters
    ----------
    path : str or path-like
        A file, e.g. the students' python.

    Returns
    -------
    pathlib.Path or None
    """
    given = pathlib.Path(os.path.abspath(path))
    for place in (given, pathlib.Path(os.path.realpath(path))):
        for parent in reversed(place.parents):
            if not os.stat(parent).st_mode & 0o001:
                return parent
    return None


def unreachable_python(python):
    """Why the students could not run ``python`` (a sentence saying what to do), or None.

    Parameters
    ----------
    python : str or path-like
        The interpreter of the students' servers and kernels.
    """
    closed = closed_parent(python)
    if closed is None:
        return None
    return (f"{python} ({os.path.realpath(python)}) is inside {closed}, which other users "
            "cannot enter, so no student's server could start: make the suite's .venv from a "
            "system python (rm -rf .venv; PYTHON=/usr/bin/python3 ./suite hub --install)")


class RosterFirstUseAuthenticator(FirstUseAuthenticator):
    """FirstUseAuthenticator that refuses a name off the roster before it touches the password
    store (the parent would store a password for any name, then the hub refuses the login)."""

    async def authenticate(self, handler, data):
        name = self.normalize_username(data.get("username", ""))
        if name not in self.allowed_users:
            return None
        return await super().authenticate(handler, data)


def _write(path, text):
    with open(path, "w") as f:
        f.write(text)


class MemoryCgroup:
    """A memory cgroup made for one student (:func:`memory_cgroup`).

    Parameters
    ----------
    path : pathlib.Path
        Its directory.
    version : int
        1 or 2, the cgroup hierarchy it is in.
    """

    def __init__(self, path, version):
        self.path, self.version = pathlib.Path(path), int(version)

    @property
    def procs(self):
        """The file a process writes ``0`` to, to join the group (both versions)."""
        return self.path / "cgroup.procs"

    @property
    def limit(self):
        """The memory limit in bytes, as the kernel reports it."""
        name = "memory.max" if self.version == 2 else "memory.limit_in_bytes"
        return int((self.path / name).read_text().split()[0])

    def remove(self):
        """Remove the group (the kernel allows it once its processes are gone): True when it is
        gone, False while a process is still in it."""
        try:
            self.path.rmdir()
        except FileNotFoundError:
            return True
        except OSError:
            return False
        return True

    def __repr__(self):
        return f"MemoryCgroup({str(self.path)!r}, version={self.version})"


def _v1_memory_dir(proc_cgroup, mountinfo):
    """This process's cgroup v1 memory directory, or None."""
    mount = None
    for line in pathlib.Path(mountinfo).read_text().splitlines():
        left, _, right = line.partition(" - ")
        fields, extra = left.split(), right.split()
        if len(extra) >= 3 and extra[0] == "cgroup" and "memory" in extra[2].split(","):
            mount = pathlib.Path(fields[4])
    if mount is None:
        return None
    for line in pathlib.Path(proc_cgroup).read_text().splitlines():
        _, controllers, path = line.split(":", 2)
        if "memory" in controllers.split(","):
            return mount / path.lstrip("/")
    return None


def memory_cgroup(name, limit, v2_base="/sys/fs/cgroup/vibelib-hub",
                  proc_cgroup="/proc/self/cgroup", mountinfo="/proc/self/mountinfo"):
    """Make (or reuse) the memory cgroup of one student, limited to ``limit`` bytes, swap off.

    cgroup v2 first (``v2_base/name``, ``memory.max``); else cgroup v1, in
    ``vibelib-hub/name`` under this process's own memory cgroup (``memory.limit_in_bytes``,
    and ``memory.memsw.limit_in_bytes`` where the kernel accounts swap).

    Parameters
    ----------
    name : str
        The group's name (the student's Unix user).
    limit : int
        Bytes, at least 1 MiB.
    v2_base : str or path-like
        The cgroup v2 directory the students' groups go in.
    proc_cgroup, mountinfo : str or path-like
        Where this process's cgroups and mounts are read from (``/proc/self/...``).

    Returns
    -------
    (MemoryCgroup or None, str)
        The group, or None and why none could be made.
    """
    limit = int(limit)
    if limit < 2**20:
        raise ValueError(f"limit must be at least 1 MiB (1048576 bytes), got {limit}")
    if not re.fullmatch(r"[a-z0-9][a-z0-9_-]{0,63}", name):     # a directory name, never a path
        raise ValueError(f"name must be lower-case letters, digits, _ and -, got {name!r}")
    why = []
    root = pathlib.Path(v2_base).parent
    if (root / "cgroup.controllers").exists():
        try:
            if "memory" not in (root / "cgroup.subtree_control").read_text().split():
                _write(root / "cgroup.subtree_control", "+memory")
            base = pathlib.Path(v2_base)
            base.mkdir(exist_ok=True)
            if "memory" not in (base / "cgroup.subtree_control").read_text().split():
                _write(base / "cgroup.subtree_control", "+memory")
            group = base / name
            group.mkdir(exist_ok=True)
            _write(group / "memory.max", str(limit))
            if (group / "memory.swap.max").exists():
                _write(group / "memory.swap.max", "0")
            return MemoryCgroup(group, 2), ""
        except OSError as error:
            why.append(f"cgroup v2 not writable ({error})")
    else:
        why.append(f"{root} is not a cgroup v2 hierarchy")
    try:
        own = _v1_memory_dir(proc_cgroup, mountinfo)
    except (OSError, ValueError) as error:
        own = None
        why.append(f"no cgroup v1 memory controller ({error})")
    if own is not None:
        try:
            group = own / "vibelib-hub" / name
            group.mkdir(parents=True, exist_ok=True)
            _write(group / "memory.limit_in_bytes", str(limit))
            if (group / "memory.memsw.limit_in_bytes").exists():   # memory + swap: no swap
                _write(group / "memory.memsw.limit_in_bytes", str(limit))
            return MemoryCgroup(group, 1), ""
        except OSError as error:
            why.append(f"cgroup v1 not writable ({error})")
    elif not why or "cgroup v1" not in why[-1]:
        why.append("no cgroup v1 memory controller mounted")
    return None, "; ".join(why)


class StudentSpawner(LocalProcessSpawner):
    """Each student's server as their own Unix user, with their own copy of the notebooks.

    At every start: the Unix user ``user_prefix + name`` is created when missing (home under
    ``home_base``, mode 0700, no login shell); ``notebooks/`` is copied into the home on the
    first start only (later starts keep the student's edits); the server and its kernels run as
    that user, in a memory cgroup when one can be made.
    """

    user_prefix = Unicode("vib-", help="Prefix of the Unix user of each hub user.").tag(config=True)
    home_base = Unicode("/home", help="Where the students' homes are made.").tag(config=True)
    notebooks_source = Unicode("", help="The notebooks each student gets a copy of.").tag(config=True)
    cgroup_base = Unicode("/sys/fs/cgroup/vibelib-hub",
                          help="cgroup v2 directory of the students' memory cgroups.").tag(config=True)

    @property
    def system_user(self):
        return self.user_prefix + self.user.name

    @property
    def home(self):
        return pathlib.Path(self.home_base) / self.system_user

    def ensure_user(self):
        """Create the Unix user and home when missing; copy the notebooks at the first start."""
        name = self.system_user
        try:
            pwd.getpwnam(name)
        except KeyError:
            self.home.parent.mkdir(parents=True, exist_ok=True)
            subprocess.run(["useradd", "--home-dir", str(self.home), "--no-create-home",
                            "--shell", "/usr/sbin/nologin", "--user-group", "--no-log-init",
                            "--comment", f"vibelib hub student {self.user.name}", name],
                           check=True, capture_output=True)
        entry = pwd.getpwnam(name)
        self.home.mkdir(mode=0o700, exist_ok=True)
        os.chown(self.home, entry.pw_uid, entry.pw_gid)
        os.chmod(self.home, 0o700)
        target = self.home / "notebooks"
        if self.notebooks_source and not target.exists():
            shutil.copytree(self.notebooks_source, target,
                            ignore=shutil.ignore_patterns(".ipynb_checkpoints"))
            for path in [target, *target.rglob("*")]:
                os.chown(path, entry.pw_uid, entry.pw_gid, follow_symlinks=False)
        return entry

    def make_preexec_fn(self, name):
        # ``name`` is the hub user's; the process runs as the student's Unix user.
        setuid = set_user_setuid(self.system_user)
        procs = None if self.cgroup is None else str(self.cgroup.procs)

        def preexec():
            if procs:                       # join the cgroup while still root, then drop
                _write(procs, "0")
            setuid()
        return preexec

    def user_env(self, env):
        entry = pwd.getpwnam(self.system_user)
        env.update(USER=entry.pw_name, HOME=entry.pw_dir, SHELL="/bin/sh")
        return env

    def check_reachable(self):
        """Refuse (RuntimeError) when the server's interpreter lies in a directory that other
        users cannot enter (a pyenv under /root): the student's server could not start."""
        why = unreachable_python(self.cmd[0])
        if why is not None:
            raise RuntimeError(why)

    async def start(self):
        self.check_reachable()
        self.ensure_user()
        if self.mem_limit:
            self.cgroup, why = memory_cgroup(self.system_user, self.mem_limit, self.cgroup_base)
        else:
            self.cgroup, why = None, "no mem_limit configured"
        if self.cgroup is None:
            self.log.warning("memory limit for %s not enforced: %s", self.system_user, why)
        else:
            self.log.info("memory limit for %s: %d bytes (cgroup v%d, %s)", self.system_user,
                          self.cgroup.limit, self.cgroup.version, self.cgroup.path)
        return await super().start()

    async def stop(self, now=False):
        await super().stop(now=now)
        if self.cgroup is not None:
            # The server has exited; its kernels may take a moment more, and until they have,
            # the group cannot be removed (it was left behind when tried only once).
            for _ in range(50):
                if self.cgroup.remove():
                    break
                await asyncio.sleep(0.1)
            else:
                self.log.warning("memory cgroup %s not removed: a process of %s is still in it",
                                 self.cgroup.path, self.system_user)

    cgroup = None


if __name__ == "__main__":
    # .venv/bin/python class/classhub.py ROSTER: the roster as the Helm values' Authenticator block.
    import sys
    names, admins = read_roster(sys.argv[1])
    print("hub:\n  config:\n    Authenticator:\n      allowed_users:")
    print("\n".join(f"        - {n}" for n in sorted(names)))
    print("      admin_users:")
    print("\n".join(f"        - {n}" for n in sorted(admins)))
