"""``./suite hub`` for a class: a real JupyterHub, its npm proxy, two students in chromium.

One hub (``./suite hub --port=P --roster=FILE``) is started for this module on free ports of
127.0.0.1, with its state and the students' homes in a temporary directory and Unix users of a
random prefix (``vt<hex>-``), all removed at the end (processes of those users, the users, their
homes). The tests run in this order and build on each other:

* a name off the roster is refused, and so is a roster student before the hub knows them only
  if the password is too short (first use sets it);
* two roster students log in, each setting their own password; JupyterLab opens on their own
  copy of the notebooks without the "official Jupyter news?" question; each runs notebook 00
  top to bottom and leaves a file of their own;
* the second student's kernel (their own Unix user) cannot read the first one's notebooks, and
  their browser cannot open the first one's server;
* after a restart of the hub, the wrong password is refused, the right one lets the first
  student in again and their file is still there.

Needs root (each student is a Unix user; useradd) and chromium: skipped with the reason
without them, failed under ``CI=true``.
"""

import json
import os
import pathlib
import pwd
import re
import secrets
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request

import pytest

import browserkit as bk

pytestmark = pytest.mark.browser

REPO = bk.REPO
sys.path.append(str(REPO / "class"))   # appended: class/voila.py must not shadow voila
import classhub  # noqa: E402

STUDENTS = ("ann", "ben")
PASSWORDS = {name: secrets.token_urlsafe(12) for name in STUDENTS}
CODE_CELLS_00 = sum(c["cell_type"] == "code" for c in json.loads(
    (REPO / "notebooks" / "00_overview.ipynb").read_text(encoding="utf-8"))["cells"])
SPAWN_MS = 150_000            # a student's first server start (30 s seen on a loaded machine)


def _need(condition, reason):
    # The policy of tests/browser/conftest.py (browser_available): skip here, fail under CI=true.
    if not condition:
        if os.environ.get("CI", "").strip().lower() in ("true", "1", "yes"):
            pytest.fail(f"CI=true and the hub tests cannot run: {reason}", pytrace=False)
        pytest.skip(f"hub tests skipped: {reason}")


def _students_python(tmp):
    """A python the students can run with the suite's packages: the suite's own venv, or, when
    its interpreter is unreachable (a pyenv under /root), a venv of the system python that
    imports the suite's site-packages (same Python minor version)."""
    closed = classhub.closed_parent(REPO / ".venv" / "bin" / "python")
    if closed is None:
        return None
    system = pathlib.Path(f"/usr/bin/python{sys.version_info.major}.{sys.version_info.minor}")
    _need(system.exists() and classhub.closed_parent(system) is None,
          f"the venv's python is inside {closed} (closed to other users) and {system} is "
          "missing")
    venv = tmp / "students-venv"
    subprocess.run([str(system), "-m", "venv", "--without-pip", str(venv)], check=True)
    site = REPO / ".venv" / "lib" / f"python{sys.version_info.major}.{sys.version_info.minor}"
    (venv / "lib" / site.name / "site-packages" / "suite_venv.pth").write_text(
        f"import site; site.addsitedir({str(site / 'site-packages')!r})\n")
    for name in ("share", "etc"):            # kernelspec, lab extensions, page config
        (venv / name).symlink_to(REPO / ".venv" / name)
    return venv


class Hub:
    """``./suite hub`` on free ports with its state in ``tmp``; :meth:`stop`, :meth:`start`."""

    def __init__(self, tmp):
        self.tmp = tmp
        self.prefix = f"vt{secrets.token_hex(2)}-"
        self.port = bk.free_port()
        self.base = f"http://127.0.0.1:{self.port}"
        self.homes = tmp / "homes"
        self.homes.mkdir(mode=0o755)
        os.chmod(tmp, 0o755)                 # students walk through it to their homes
        self.roster = tmp / "roster.txt"
        self.roster.write_text("# test class\nida instructor\n" + "\n".join(STUDENTS) + "\n")
        self.env = dict(os.environ, VIBELIB_HUB_STATE=str(tmp / "state"),
                        VIBELIB_HUB_HOMES=str(self.homes), VIBELIB_HUB_USER_PREFIX=self.prefix,
                        VIBELIB_HUB_API_PORT=str(bk.free_port()),
                        VIBELIB_HUB_PROXY_API_PORT=str(bk.free_port()),
                        VIBELIB_HUB_MEM_LIMIT="2G")
        venv = _students_python(tmp)
        if venv is not None:
            self.env["VIBELIB_HUB_VENV"] = str(venv)
        self.proc = None
        self.log_path = tmp / "hub.log"

    def home(self, name):
        return self.homes / (self.prefix + name)

    def start(self, timeout=90):
        self._log = open(self.log_path, "ab")
        self.proc = subprocess.Popen(
            [str(REPO / "suite"), "hub", f"--port={self.port}", f"--roster={self.roster}"],
            cwd=str(REPO), env=self.env, stdout=self._log, stderr=subprocess.STDOUT,
            stdin=subprocess.DEVNULL, start_new_session=True)
        deadline = time.monotonic() + timeout
        while True:
            if self.proc.poll() is not None:
                raise RuntimeError(f"the hub exited ({self.proc.returncode}):\n{self.log()}")
            try:
                with urllib.request.urlopen(self.base + "/hub/login", timeout=5) as r:
                    if r.status == 200:
                        return
            except (urllib.error.URLError, OSError):
                pass
            if time.monotonic() > deadline:
                raise RuntimeError(f"the hub did not answer within {timeout} s:\n{self.log()}")
            time.sleep(0.5)

    def log(self, n=4000):
        return self.log_path.read_text(errors="replace")[-n:]

    def stop(self):
        """SIGTERM the hub (it stops every student's server and the proxy), then SIGKILL
        whatever of its process group and of the test users is still alive."""
        if self.proc is not None and self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
            try:
                self.proc.wait(60)
            except subprocess.TimeoutExpired:
                pass
        if self.proc is not None:
            try:
                os.killpg(self.proc.pid, signal.SIGKILL)
            except (ProcessLookupError, PermissionError):
                pass
            self._log.close()
        self._kill_students()

    def users(self):
        return [p.pw_name for p in pwd.getpwall() if p.pw_name.startswith(self.prefix)]

    def _kill_students(self):
        import psutil
        users = set(self.users())
        for p in psutil.process_iter(["username"]):
            if p.info["username"] in users:
                try:
                    p.kill()
                except psutil.Error:
                    pass

    def remove(self):
        """Stop everything, then remove the test's Unix users (and their groups)."""
        self.stop()
        time.sleep(0.5)
        self._kill_students()
        for name in self.users():
            subprocess.run(["userdel", "--force", name], capture_output=True)
            subprocess.run(["groupdel", name], capture_output=True)


@pytest.fixture(scope="module")
def hub(browser_available):
    _need(hasattr(os, "geteuid") and os.geteuid() == 0,
          "they run as root (each student is a Unix user made with useradd)")
    _need(shutil.which("useradd") and shutil.which("npm"), "useradd and npm are needed")
    install = subprocess.run([str(REPO / "suite"), "hub", "--install"], cwd=str(REPO),
                             capture_output=True, text=True)
    assert install.returncode == 0, f"./suite hub --install failed:\n{install.stderr[-3000:]}"
    # Not under pytest's basetemp: that is mode 0700, and the students must reach their homes.
    h = Hub(pathlib.Path(tempfile.mkdtemp(prefix="vibelib-hub-")))
    try:
        h.start()
        yield h
    finally:
        h.remove()
        shutil.rmtree(h.tmp, ignore_errors=True)
        assert not h.users(), f"test users left behind: {h.users()}"


@pytest.fixture(scope="module")
def pages(hub, browser):
    """One browser context (own cookies) per student, kept for the module."""
    out = {name: bk.new_page(browser) for name in STUDENTS}
    yield out
    for p in out.values():
        bk.close_page(p)


def _login(page, hub, name, password):
    page.goto(hub.base + "/hub/login", wait_until="domcontentloaded")
    page.fill("#username_input", name)
    page.fill("#password_input", password)
    page.click("#login_submit")
    page.wait_for_load_state("domcontentloaded")


def _refused(page):
    return "/hub/login" in page.url and page.locator(".login_error").count() == 1


def test_off_roster_and_short_password_refused(hub, browser):
    page = bk.new_page(browser)
    try:
        _login(page, hub, "mallory", "a-long-enough-password")
        assert _refused(page), f"a name off the roster got in: {page.url}"
        # The login page tells a student that their first login chooses the password.
        note = page.locator(".announcement").inner_text()
        assert "choose a password" in note and "at least 8 characters" in note, note
        _login(page, hub, STUDENTS[0], "short")
        assert _refused(page), "a first password shorter than 8 characters was accepted"
    finally:
        bk.close_page(page)
    # Neither attempt stored a password (the off-roster name never reaches the store).
    import dbm
    path = str(pathlib.Path(hub.env["VIBELIB_HUB_STATE"]) / "passwords.dbm")
    try:
        with dbm.open(path, "r") as db:
            stored = [k.decode() for k in db.keys()]
    except dbm.error:
        stored = []
    assert stored == [], stored


def _open_lab(page, hub, name):
    try:
        page.wait_for_url(f"**/user/{name}/lab**", timeout=SPAWN_MS, wait_until="commit")
        page.wait_for_selector(".jp-DirListing-item", timeout=90_000)
    except Exception as error:
        raise AssertionError(f"{name}'s JupyterLab did not open ({error}); the page is at "
                             f"{page.url}: {page.inner_text('body')[:500]!r}\n"
                             f"hub log:\n{hub.log()}") from None


def _listing(page):
    return page.locator(".jp-DirListing-item .jp-DirListing-itemText").all_inner_texts()


def _run_all(page, notebook):
    """Open ``notebook`` in JupyterLab, run every cell and wait until each has run."""
    page.locator(".jp-DirListing-item", has_text=notebook).dblclick()
    panel = page.locator(".jp-NotebookPanel:visible")
    panel.locator(".jp-Notebook-cell").first.wait_for(timeout=60_000)
    # The kernel is up (the status bar says Idle) before Run All, which is refused before.
    page.wait_for_function(
        "() => /\\|\\s*Idle/.test((document.querySelector('.jp-StatusBar-Widget, "
        "#jp-main-statusbar') || {}).innerText || '')", timeout=90_000, polling=250)
    page.locator(".lm-MenuBar-itemLabel", has_text="Run").first.click()
    page.locator(".lm-Menu-itemLabel", has_text="Run All Cells").first.click()
    try:
        page.wait_for_function(
            "() => { const p = document.querySelector('.jp-NotebookPanel:not(.lm-mod-hidden)');"
            " const prompts = Array.from(p.querySelectorAll('.jp-CodeCell .jp-InputPrompt'));"
            " return prompts.length && prompts.every(e => /\\[\\d+\\]/.test(e.textContent)); }",
            timeout=120_000, polling=250)
    except Exception as error:
        state = page.evaluate(
            "() => Array.from(document.querySelectorAll('.jp-NotebookPanel:not(.lm-mod-hidden) "
            ".jp-CodeCell .jp-InputPrompt')).map(e => e.textContent)")
        raise AssertionError(f"{notebook} did not run to the end ({error}): prompts {state}; "
                             f"{page.inner_text('body')[:800]!r}") from None
    return panel


def _run_cell(page, code, tag):
    """Append a code cell (``code``, whose first line is the comment ``# tag``) below the
    active cell of the open notebook, run it and return its prompt and output text."""
    page.locator(".jp-NotebookPanel:visible .jp-Notebook").first.focus()
    page.keyboard.press("Escape")                # command mode
    page.keyboard.press("b")                     # a new cell below the active one
    page.keyboard.press("Enter")                 # edit it
    page.keyboard.insert_text(f"# {tag}\n{code}")
    page.keyboard.press("Shift+Enter")
    find = ("(tag) => { const c = Array.from(document.querySelectorAll("
            "'.jp-NotebookPanel:not(.lm-mod-hidden) .jp-CodeCell'))"
            ".find(c => c.querySelector('.jp-InputArea').textContent.includes('# ' + tag));"
            " const o = c && c.querySelector('.jp-OutputArea-output');")
    page.wait_for_function(find + " return !!(o && o.innerText.trim()); }", arg=tag,
                           timeout=60_000, polling=250)
    return page.evaluate(find + " return c.querySelector('.jp-InputPrompt').textContent"
                         " + ' ' + o.innerText; }", tag)


def test_students_log_in_with_their_own_passwords_and_run_a_notebook(hub, pages):
    for name in STUDENTS:
        page = pages[name]
        _login(page, hub, name, PASSWORDS[name])
        _open_lab(page, hub, name)
        names = _listing(page)
        assert "04_pulse_responses.ipynb" in names, names
        home = hub.home(name)
        assert (home / "notebooks" / "00_overview.ipynb").exists()
        st = home.stat()
        assert st.st_uid == pwd.getpwnam(hub.prefix + name).pw_uid and st.st_mode & 0o077 == 0
        # The student's server gzips JupyterLab's scripts (class/jupyter_server_config.json),
        # through the hub's proxy.
        main = page.evaluate("() => Array.from(document.scripts, s => s.src)"
                             ".find(u => /\\/static\\/lab\\/main\\.[0-9a-f]+\\.js/.test(u))")
        response = page.request.get(main, headers={"Accept-Encoding": "gzip"})
        assert response.ok and response.headers.get("content-encoding") == "gzip", \
            (main, response.status, response.headers)
    for name in STUDENTS:
        page = pages[name]
        _run_all(page, "00_overview.ipynb")
        problems = bk.page_problems(page)
        assert not problems, problems
        out = _run_cell(page, "import os\n"
                        f"open('edit-by-{name}.txt', 'w').write('{name}')\n"
                        "print('VIBELIB-OK', os.getuid(), os.getcwd())", "check-own")
        assert "VIBELIB-OK" in out and str(pwd.getpwnam(hub.prefix + name).pw_uid) in out, out
        # The check cell's count follows every code cell of notebook 00: all ran in this kernel.
        assert out.startswith(f"[{CODE_CELLS_00 + 1}]"), out
        assert page.get_by_text("official Jupyter news").count() == 0, \
            "JupyterLab asked about Jupyter news"
        assert (hub.home(name) / "notebooks" / f"edit-by-{name}.txt").read_text() == name


def test_each_students_kernel_runs_under_their_memory_limit(hub, pages):
    """The student's kernel is in their own memory cgroup, limited to the hub's mem_limit
    (2 GiB here); class/classhub.py makes it with cgroup v2 or, on this machine, v1. That the kernel
    then kills a process past the limit is tested in tests/test_class_config.py."""
    if "not enforced" in hub.log(200_000):
        pytest.skip("the hub could not make memory cgroups here: " +
                    hub.log(200_000).split("not enforced", 1)[1].splitlines()[0])
    ann = STUDENTS[0]
    out = _run_cell(pages[ann], "import pathlib\n"
                    "for line in open('/proc/self/cgroup').read().splitlines():\n"
                    "    n, ctl, path = line.split(':', 2)\n"
                    "    if 'memory' in ctl.split(',') or (n == '0' and 'vibelib-hub' in path):\n"
                    "        d = pathlib.Path('/sys/fs/cgroup', 'memory' if ctl else '', "
                    "path.lstrip('/'))\n"
                    "        f = d / ('memory.limit_in_bytes' if ctl else 'memory.max')\n"
                    "        print('VIBELIB-CG', path, f.read_text().strip())", "check-cgroup")
    assert "VIBELIB-CG" in out and f"vibelib-hub/{hub.prefix}{ann}" in out, out
    assert str(2 * 2**30) in out, out
    assert f"memory limit for {hub.prefix}{ann}: {2 * 2**30} bytes" in hub.log(200_000)


def test_a_student_cannot_read_another_students_files(hub, pages):
    ann, ben = STUDENTS
    target = hub.home(ann) / "notebooks" / "00_overview.ipynb"
    out = _run_cell(pages[ben], "try:\n"
                    f"    open({str(target)!r}).read(); print('VIBELIB-READ')\n"
                    "except PermissionError:\n    print('VIBELIB-DENIED')", "check-other")
    assert "VIBELIB-DENIED" in out, f"{ben} read {ann}'s notebook: {out}"
    # Nor through the hub: ben's cookies do not open ann's server.
    page = pages[ben]
    response = page.request.get(f"{hub.base}/user/{ann}/api/contents/00_overview.ipynb",
                                max_redirects=0)
    assert response.status in (302, 403, 404), response.status
    assert ann not in page.url


def test_edits_survive_a_hub_restart_and_the_password_is_needed(hub, browser):
    ann = STUDENTS[0]
    groups = re.findall(r"memory limit for \S+: \d+ bytes \(cgroup v\d, (\S+)\)",
                        hub.log(200_000))
    hub.stop()
    # The hub's stop stopped each student's server and removed their memory cgroup.
    assert [g for g in groups if os.path.exists(g)] == [], groups
    hub.start()
    page = bk.new_page(browser)
    try:
        _login(page, hub, ann, PASSWORDS[ann] + "x")
        assert _refused(page), "a wrong password was accepted"
        _login(page, hub, ann, PASSWORDS[ann])
        _open_lab(page, hub, ann)
        page.wait_for_function(
            "(f) => Array.from(document.querySelectorAll('.jp-DirListing-itemText'))"
            ".some(e => e.innerText.trim() === f)", arg=f"edit-by-{ann}.txt", timeout=30_000)
        assert f"edit-by-{STUDENTS[1]}.txt" not in _listing(page)
    finally:
        bk.close_page(page)
