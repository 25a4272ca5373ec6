"""JupyterHub for a class on one machine (``./suite hub --roster=FILE``).

Everything that varies comes from the environment, set by ``./suite hub`` (and by the tests):

==========================  ====================================================  ==============
variable                    what                                                  default
==========================  ====================================================  ==============
VIBELIB_HUB_ROSTER          the roster file (see classhub.read_roster)            (required)
VIBELIB_HUB_IP / _PORT      where students connect                                127.0.0.1:8000
VIBELIB_HUB_API_PORT        the hub's own port (proxy to hub, 127.0.0.1)          8081
VIBELIB_HUB_PROXY_API_PORT  the proxy's REST API (127.0.0.1)                      8001
VIBELIB_HUB_STATE           database, cookie secret, password hashes (0700)      class/state
VIBELIB_HUB_HOMES           where the students' homes are made                    /home
VIBELIB_HUB_USER_PREFIX     prefix of each student's Unix user                    vib-
VIBELIB_HUB_MEM_LIMIT       memory limit per student (server and kernels)         1G
VIBELIB_HUB_IDLE_TIMEOUT    seconds without activity before a server is culled    3600
VIBELIB_HUB_VENV            the environment of the students' servers and kernels  the suite's
==========================  ====================================================  ==============

The students' servers run the suite's own environment (``.venv``): its interpreter must be
reachable by unprivileged users, i.e. made from a system python (``/usr/bin/python3``, what a
fresh machine and CI have), not from a pyenv under ``/root`` (mode 0700);
``PYTHON=/usr/bin/python3 ./suite hub --install`` makes the venv from that one. The hub refuses
to start, with a message saying so, when it is not (and the spawner too, should it change). ``VIBELIB_HUB_VENV`` exists for the tests
on such a machine (they build a venv of the system python that imports the suite's packages).
"""

import os
import pathlib
import sys

HERE = pathlib.Path(__file__).resolve().parent
REPO = HERE.parent
VENV_BIN = pathlib.Path(sys.executable).parent
sys.path.append(str(HERE))   # appended: class/voila.py must not shadow the voila package

import classhub  # noqa: E402

c = get_config()  # noqa: F821  (JupyterHub gives config files this function)
env = os.environ.get

state = pathlib.Path(env("VIBELIB_HUB_STATE", str(HERE / "state")))
state.mkdir(mode=0o700, parents=True, exist_ok=True)
os.chmod(state, 0o700)
allowed, instructors = classhub.read_roster(env("VIBELIB_HUB_ROSTER"))

# -- network: everything on 127.0.0.1 unless told ---------------------------------------------
c.JupyterHub.ip = env("VIBELIB_HUB_IP", "127.0.0.1")
c.JupyterHub.port = int(env("VIBELIB_HUB_PORT", "8000"))
c.JupyterHub.hub_ip = "127.0.0.1"
c.JupyterHub.hub_port = int(env("VIBELIB_HUB_API_PORT", "8081"))
c.ConfigurableHTTPProxy.api_url = f"http://127.0.0.1:{env('VIBELIB_HUB_PROXY_API_PORT', '8001')}"
# The proxy from npm, installed in class/node_modules by ./suite's set-up (never globally).
c.ConfigurableHTTPProxy.command = [str(HERE / "node_modules" / ".bin" / "configurable-http-proxy")]
c.ConfigurableHTTPProxy.pid_file = str(state / "proxy.pid")

# -- state that must survive restarts -----------------------------------------------------------
c.JupyterHub.db_url = f"sqlite:///{state / 'jupyterhub.sqlite'}"
c.JupyterHub.cookie_secret_file = str(state / "cookie_secret")
c.JupyterHub.pid_file = str(state / "jupyterhub.pid")
c.JupyterHub.cleanup_servers = True        # the hub's stop stops every student's server

# -- who may log in: the roster; each student sets their own password at first login ------------
c.JupyterHub.authenticator_class = classhub.RosterFirstUseAuthenticator
c.Authenticator.allowed_users = allowed
c.Authenticator.admin_users = instructors
c.FirstUseAuthenticator.dbm_path = str(state / "passwords.dbm")
c.FirstUseAuthenticator.create_users = True     # only roster names get this far (see classhub)
c.FirstUseAuthenticator.min_password_length = 8
# The login page says what the first login does: nothing else tells a student.
c.JupyterHub.template_vars = {"announcement_login": (
    "First time here? Log in with your name from the class list and choose a password "
    f"(at least {c.FirstUseAuthenticator.min_password_length} characters): it becomes yours, "
    "and you need it every time after.")}

# -- each student a Unix user with their own copy of the notebooks ------------------------------
c.JupyterHub.spawner_class = classhub.StudentSpawner
c.StudentSpawner.user_prefix = env("VIBELIB_HUB_USER_PREFIX", "vib-")
c.StudentSpawner.home_base = env("VIBELIB_HUB_HOMES", "/home")
c.StudentSpawner.notebooks_source = str(REPO / "notebooks")
venv = pathlib.Path(env("VIBELIB_HUB_VENV", str(REPO / ".venv")))
c.Spawner.cmd = [str(venv / "bin" / "python"), "-m", "jupyterhub.singleuser"]
# Refused now, not at the first student's login (a 500 in the room); SystemExit, so that the
# instructor reads one sentence rather than a traceback.
why = classhub.unreachable_python(c.Spawner.cmd[0])
if why is not None:
    sys.exit(f"./suite hub: {why}")
c.Spawner.notebook_dir = "~/notebooks"
c.Spawner.default_url = "/lab"
c.Spawner.mem_limit = env("VIBELIB_HUB_MEM_LIMIT", "1G")
c.Spawner.environment = {
    # The suite's environment is the kernel: the venv first on PATH (its python3 kernelspec
    # runs "python"), nothing from the hub's own environment.
    "PATH": f"{venv / 'bin'}:/usr/local/bin:/usr/bin:/bin",
    "VIRTUAL_ENV": str(venv),
}
c.Spawner.env_keep = ["LANG", "LC_ALL"]
idle = int(env("VIBELIB_HUB_IDLE_TIMEOUT", "3600"))
c.Spawner.args = [
    # Idle kernels are shut down inside each server too (the culler below stops servers).
    f"--MappingKernelManager.cull_idle_timeout={max(idle // 2, 60)}",
    "--MappingKernelManager.cull_interval=60",
    "--ServerApp.terminals_enabled=False",
]
c.Spawner.http_timeout = 60
c.Spawner.start_timeout = 90

# -- idle servers culled ------------------------------------------------------------------------
c.JupyterHub.load_roles = [{
    "name": "idle-culler",
    "scopes": ["list:users", "read:users:activity", "read:servers", "delete:servers"],
    "services": ["idle-culler"],
}]
c.JupyterHub.services = [{
    "name": "idle-culler",
    "command": [sys.executable, "-m", "jupyterhub_idle_culler", f"--timeout={idle}",
                f"--cull-every={max(min(idle // 4, 300), 10)}"],
}]
