"""The plan editor's page in a real browser: headless Chromium through chromedriver (Debian's
``chromium`` and ``chromium-driver``, Selenium from PyPI). Skipped, with one line saying why,
when any of them is missing; CI (.ci/run) installs them."""
from __future__ import annotations

import os
import shutil
import tempfile
import threading
import time
from pathlib import Path

import numpy as np
import pytest

import plans
from offline.editor.server import EditorServer

CHROMIUM_FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                  "--no-first-run", "--disable-background-networking",
                  "--disable-component-update", "--disable-sync", "--window-size=1500,950"]


def chromium_paths():
    """(chromium, chromedriver) or a reason string why the browser tests cannot run."""
    try:
        import selenium  # noqa: F401
    except ImportError:
        return "selenium is not installed (pip install -e '.[test]')"
    browser = os.environ.get("CHROMIUM") or shutil.which("chromium") or shutil.which("chromium-browser")
    driver = os.environ.get("CHROMEDRIVER") or shutil.which("chromedriver")
    if not browser or not driver:
        return "chromium or chromedriver not found (apt-get install chromium chromium-driver)"
    return browser, driver


def start_chromium(profile: str):
    """A headless Chromium (fresh profile ``profile``) driven by Selenium."""
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service
    browser, driver = chromium_paths()
    opts = webdriver.ChromeOptions()
    opts.binary_location = browser
    for f in CHROMIUM_FLAGS + [f"--user-data-dir={profile}"]:
        opts.add_argument(f)
    return webdriver.Chrome(service=Service(driver), options=opts)


@pytest.fixture(scope="module")
def browser():
    found = chromium_paths()
    if isinstance(found, str):
        pytest.skip(f"browser tests skipped: {found}")
    profile = tempfile.mkdtemp(prefix="editor-chromium-")
    drv = start_chromium(profile)
    drv.set_script_timeout(60)
    yield drv
    drv.quit()
    shutil.rmtree(profile, ignore_errors=True)


@pytest.fixture()
def editor(tmp_path):
    shutil.copy(plans.data_path("seed.yaml"), tmp_path / "seed.yaml")
    srv = EditorServer(tmp_path / "seed.yaml", port=0)
    threading.Thread(target=srv.serve_forever, kwargs={"poll_interval": 0.05}, daemon=True).start()
    yield srv, tmp_path
    srv.shutdown()
    srv.server_close()


def wait_for(fn, timeout=30.0, what="condition"):
    t0 = time.time()
    while time.time() - t0 < timeout:
        v = fn()
        if v:
            return v
        time.sleep(0.05)
    raise AssertionError(f"timed out waiting for {what}")


def type_into(drv, field_id, text):
    """Replace an input's value as a user does: the page refills its fields when a request it
    sent comes back, so wait until none is in flight and the field is empty, then type."""
    from selenium.webdriver.common.by import By
    from selenium.webdriver.common.keys import Keys
    wait_for(lambda: drv.execute_script("return !window.editor.state.inflight"), what="page idle")
    el = drv.find_element(By.ID, field_id)

    def cleared():
        el.clear()
        return el.get_attribute("value") == ""
    wait_for(cleared, what=f"{field_id} cleared")
    el.send_keys(text, Keys.ENTER)


def open_page(drv, srv):
    drv.get(srv.url)
    wait_for(lambda: drv.execute_script("return document.body.dataset.ready === '1'"), what="page ready")


def click_plan(drv, x, y):
    """Click the plan canvas at plan-frame point (x, y) metres."""
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.by import By
    canvas = drv.find_element(By.ID, "plan")
    px, py = drv.execute_script("return window.editor.clientPoint(arguments[0], arguments[1])", x, y)
    w, h = canvas.size["width"], canvas.size["height"]
    ActionChains(drv).move_to_element_with_offset(canvas, int(round(px - w / 2)),
                                                  int(round(py - h / 2))).click().perform()


def test_insert_edit_save_play(browser, editor, tmp_path_factory):
    from selenium.webdriver.common.by import By
    srv, folder = editor
    drv = browser
    open_page(drv, srv)
    assert "seed.yaml" in drv.find_element(By.ID, "docname").text
    n0 = drv.execute_script("return window.editor.state.doc.nodes.length")
    assert n0 == 69

    # INSERT: a node where there is none, values from the interpolation there
    drv.find_element(By.CSS_SELECTOR, "input[name=mode][value=insert]").click()
    click_plan(drv, 5.0, 9.5)
    wait_for(lambda: drv.execute_script("return window.editor.state.doc.nodes.length") == 70,
             what="inserted node")
    new = drv.execute_script("return window.editor.state.doc.nodes[69]")
    assert abs(new[0] - 5.0) < 0.1 and abs(new[1] - 9.5) < 0.1
    a, b, c = plans.seed_plan().query_one(new[0], new[1])
    assert new[2] == pytest.approx(a, abs=1e-6) and new[3] == pytest.approx(np.degrees(b), abs=1e-4)
    assert drv.find_element(By.ID, "nodeidx").text.startswith("69")

    # EDIT: an invalid value shows PlanError's message next to the field and Save is refused
    type_into(drv, "f-accel", "1.5")
    wait_for(lambda: drv.find_element(By.ID, "e-accel").text, what="error next to the field")
    assert drv.find_element(By.ID, "e-accel").text == "seed.yaml: nodes[69].accel: 1.5 is outside [0, 1]"
    assert not drv.find_element(By.ID, "save").is_enabled()
    # ... then a valid one
    type_into(drv, "f-accel", "0.625")
    wait_for(lambda: drv.find_element(By.ID, "save").is_enabled(), what="valid again")
    assert drv.find_element(By.ID, "e-accel").text == ""
    type_into(drv, "f-body_dir", "-33.5")
    wait_for(lambda: drv.execute_script("return window.editor.state.doc.nodes[69][3]") == -33.5,
             what="body_dir edited")
    # undo and redo the body_dir edit
    drv.find_element(By.ID, "undo").click()
    assert drv.execute_script("return window.editor.state.doc.nodes[69][3]") == new[3]
    drv.find_element(By.ID, "redo").click()
    assert drv.execute_script("return window.editor.state.doc.nodes[69][3]") == -33.5

    # SAVE and check the YAML on disk
    before = (folder / "seed.yaml").read_bytes()
    drv.find_element(By.ID, "save").click()
    wait_for(lambda: (folder / "seed.yaml").read_bytes() != before, what="file written")
    wait_for(lambda: "saved seed.yaml" in drv.find_element(By.ID, "status").text, what="saved message")
    back = plans.load_plan(folder / "seed.yaml")
    assert len(back) == 70
    assert back.accel[69] == 0.625 and np.degrees(back.body_dir[69]) == pytest.approx(-33.5)
    assert tuple(back.positions[69]) == (new[0], new[1])
    ref = tmp_path_factory.mktemp("ref") / "seed.yaml"
    plans.save_plan(back, ref, header=_header(before))
    assert (folder / "seed.yaml").read_bytes() == ref.read_bytes()

    # PLAY: the paper's starts against the default defender, animated; the outcome shows
    drv.find_element(By.ID, "play").click()
    summary = wait_for(lambda: drv.find_elements(By.ID, "outcome-summary"), what="play outcome")[0]
    assert "of 8 succeeded" in summary.text
    rows = drv.find_elements(By.CSS_SELECTOR, "#outcomes div.success, #outcomes div.lost, #outcomes div.timeout")
    assert len(rows) == 8
    wait_for(lambda: drv.execute_script("return !window.editor.state.playing"), timeout=60,
             what="animation end")
    drv.find_element(By.ID, "stepback").click()
    assert drv.execute_script("return window.editor.state.frame") >= 0
    shot = Path(tempfile.gettempdir()) / "editor-test-screenshot.png"
    drv.save_screenshot(str(shot))
    assert shot.stat().st_size > 10_000
    print(f"screenshot: {shot}")


def _header(data: bytes) -> str:
    from offline.editor.document import read_header
    return read_header(data.decode())


def test_drag_a_node_and_an_arrowhead(browser, editor):
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.by import By
    srv, folder = editor
    drv = browser
    open_page(drv, srv)
    n = drv.execute_script("return window.editor.state.doc.nodes[10]")
    canvas = drv.find_element(By.ID, "plan")
    w, h = canvas.size["width"], canvas.size["height"]

    def at(x, y):
        px, py = drv.execute_script("return window.editor.clientPoint(arguments[0], arguments[1])", x, y)
        return int(round(px - w / 2)), int(round(py - h / 2))

    # drag the node by 1 m in x
    sx, sy = at(n[0], n[1])
    tx, ty = at(n[0] + 1.0, n[1])
    ActionChains(drv).move_to_element_with_offset(canvas, sx, sy).click_and_hold() \
        .move_to_element_with_offset(canvas, (sx + tx) // 2, sy) \
        .move_to_element_with_offset(canvas, tx, ty).release().perform()
    moved = drv.execute_script("return window.editor.state.doc.nodes[10]")
    assert abs(moved[0] - (n[0] + 1.0)) < 0.1 and abs(moved[1] - n[1]) < 0.1
    # drag its body-direction arrowhead to point straight up (+y): body_dir 90
    import math
    b = math.radians(moved[3])
    hx, hy = at(moved[0] + 1.3 * math.cos(b), moved[1] + 1.3 * math.sin(b))
    ux, uy = at(moved[0], moved[1] + 2.0)
    ActionChains(drv).move_to_element_with_offset(canvas, hx, hy).click_and_hold() \
        .move_to_element_with_offset(canvas, ux, uy).release().perform()
    assert drv.execute_script("return window.editor.state.doc.nodes[10][3]") == pytest.approx(90.0, abs=2)
    wait_for(lambda: drv.execute_script("return window.editor.state.error === null && "
                                        "!window.editor.state.inflight"), what="view")
    assert drv.find_element(By.ID, "dirty").text.strip().startswith("●")


# ---------------------------------------------------------------- a library, its cells read lazily

def _serve_library(folder: Path, text: str) -> EditorServer:
    (folder / "library.yaml").write_text(text)
    srv = EditorServer(folder / "library.yaml", port=0)
    threading.Thread(target=srv.serve_forever, kwargs={"poll_interval": 0.05}, daemon=True).start()
    return srv


def test_library_cells_are_asked_for_when_needed(browser, tmp_path, tmp_path_factory):
    """The page opens a library with cell 0 only, asks for a chosen cell alone, for all of
    them before the blend and saving, and saves save_library's bytes."""
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support.ui import Select
    from offline.editor import document as docmod
    drv = browser
    srv = _serve_library(tmp_path, Path(plans.data_path("library.yaml")).read_text())
    js = lambda expr: drv.execute_script("return " + expr)     # noqa: E731
    try:
        drv.get(srv.url + "#nocellload")           # no background reading: only on request
        drv.refresh()                               # (a new hash alone does not reload)
        wait_for(lambda: js("document.body.dataset.ready === '1'"), what="page ready")
        assert js("window.editor.state.stats.lazyCells") == 34
        assert js("window.editor.cells.fetches") == []
        assert "34 not read yet" in drv.find_element(By.ID, "docname").text
        want = docmod.read_document(tmp_path / "library.yaml", "library.yaml")
        Select(drv.find_element(By.ID, "cell")).select_by_value("12")
        wait_for(lambda: js("window.editor.state.cell === 12 && window.editor.state.view !== null "
                            "&& !window.editor.state.inflight"), what="cell 12 shown")
        assert js("window.editor.cells.fetches") == [[12]]
        assert js("window.editor.state.doc.cells[12].values") == want["cells"][12]["values"]
        assert js("window.editor.state.error") is None
        # edit a node of cell 12 (others still unread): its view is redrawn
        for i in (20, 27, 33, 40):
            x, y = want["positions"][i]
            click_plan(drv, x, y)
            if drv.find_element(By.ID, "nodeidx").text.startswith(str(i)):
                break
        node = int(drv.find_element(By.ID, "nodeidx").text.split()[0])
        type_into(drv, "f-accel", "0.25")
        wait_for(lambda: js(f"window.editor.state.doc.cells[12].values[{node}][0] === 0.25 && "
                            "!window.editor.state.inflight"), what="edited")
        assert js("window.editor.state.error") is None
        assert len(js("window.editor.cells.missing()")) == 33
        # the blended plan needs every cell: the page reads them first
        drv.find_element(By.ID, "blend").click()
        wait_for(lambda: js("window.editor.state.blend && window.editor.state.blendNodes !== null"),
                 timeout=60, what="blend view")
        assert js("window.editor.cells.missing()") == []
        assert js("window.editor.state.doc.cells[12].values[%d][0]" % node) == 0.25
        drv.find_element(By.ID, "blend").click()
        before = (tmp_path / "library.yaml").read_bytes()
        drv.find_element(By.ID, "save").click()
        wait_for(lambda: (tmp_path / "library.yaml").read_bytes() != before, what="file written")
        back = plans.load_library(tmp_path / "library.yaml")
        lib = plans.load_library(plans.data_path("library.yaml"))
        for k, (p, q) in enumerate(zip(lib.plans, back.plans)):
            assert np.array_equal(p.positions, q.positions) and np.array_equal(p.body_dir, q.body_dir)
            assert np.array_equal(p.accel, q.accel) == (k != 12)
        assert back.plans[12].accel[node] == 0.25
        # save_library's bytes for the edited library, its metadata as in the file (the page's
        # JavaScript sends 4.0 back as 4: the file's number types are kept where equal)
        acc = lib.plans[12].accel.copy()
        acc[node] = 0.25
        ref_lib = plans.PlanLibrary(lib.obstacle_positions, [
            q.with_values(acc, q.body_dir, q.ball_dir) if i == 12 else q
            for i, q in enumerate(lib.plans)], lib.metadata)
        ref = tmp_path_factory.mktemp("ref") / "library.yaml"
        plans.save_library(ref_lib, ref, header=want["header"])
        assert (tmp_path / "library.yaml").read_bytes() == ref.read_bytes()
    finally:
        srv.shutdown()
        srv.server_close()


def test_library_cells_are_read_in_the_background_and_a_broken_one_says_so(browser, tmp_path):
    from selenium.webdriver.common.by import By
    drv = browser
    js = lambda expr: drv.execute_script("return " + expr)     # noqa: E731
    text = Path(plans.data_path("library.yaml")).read_text()
    srv = _serve_library(tmp_path, text)
    try:
        drv.get(srv.url)
        wait_for(lambda: js("document.body.dataset.ready === '1'"), what="page ready")
        wait_for(lambda: js("window.editor.state.stats.allCellsMs"), timeout=60, what="all cells")
        assert js("window.editor.cells.missing()") == []
        assert "not read yet" not in drv.find_element(By.ID, "docname").text
    finally:
        srv.shutdown()
        srv.server_close()
    lines = text.split("\n")
    k = lines.index("  nodes:", lines.index("- obstacle: [-30.0, 0.0]")) + 1   # cell 7's first node
    lines[k] = lines[k].replace("accel: ", "accel: 1", 1)            # 1.9..., outside [0, 1]
    srv = _serve_library(tmp_path, "\n".join(lines))
    try:
        with pytest.raises(plans.PlanError) as exc:
            plans.load_library(tmp_path / "library.yaml")
        message = str(exc.value).replace(str(tmp_path / "library.yaml"), "library.yaml")
        drv.get(srv.url)
        wait_for(lambda: js("document.body.dataset.ready === '1'"), what="page ready")
        wait_for(lambda: drv.find_element(By.ID, "status").text == message, what="the cell's error")
        before = (tmp_path / "library.yaml").read_bytes()
        drv.find_element(By.ID, "save").click()
        wait_for(lambda: drv.find_element(By.ID, "status").text == "not saved: " + message,
                 what="save refused")
        assert (tmp_path / "library.yaml").read_bytes() == before
    finally:
        srv.shutdown()
        srv.server_close()
