"""The plan editor's HTTP API (offline.editor.server): load, edit, validate, save, play, replay,
evolve; refused paths, hosts and origins; malformed requests leave the file on disk untouched."""
from __future__ import annotations

import http.client
import json
import os
import shutil
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest

import plans
from offline.editor import document as docmod
from offline.editor.server import EditorServer
from offline.simulate import Simulator, paper_starts
from agent.skills.dribble import DribbleSkill

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture()
def folder(tmp_path):
    shutil.copy(plans.data_path("seed.yaml"), tmp_path / "seed.yaml")
    shutil.copy(plans.data_path("library.yaml"), tmp_path / "library.yaml")
    return tmp_path


@pytest.fixture()
def server(folder):
    srv = EditorServer(folder / "seed.yaml", port=0)
    t = threading.Thread(target=srv.serve_forever, kwargs={"poll_interval": 0.05}, daemon=True)
    t.start()
    yield srv
    srv.shutdown()
    srv.server_close()


def call(srv, method, path, body=None, headers=None, raw=None):
    conn = http.client.HTTPConnection("127.0.0.1", srv.port, timeout=60)
    h = dict(headers or {})
    data = raw
    if body is not None:
        data = json.dumps(body).encode()
        h.setdefault("Content-Type", "application/json")
    conn.request(method, path, body=data, headers=h)
    r = conn.getresponse()
    text = r.read()
    conn.close()
    try:
        return r.status, json.loads(text)
    except ValueError:
        return r.status, text


def opened(srv, name=None):
    st, r = call(srv, "GET", "/api/open" + (f"?name={name}" if name else ""))
    assert st == 200, r
    return r["document"]


# ---------------------------------------------------------------- load, view, save

def test_open_plan_matches_the_file(server, folder):
    doc = opened(server)
    plan = plans.load_plan(folder / "seed.yaml")
    assert doc["kind"] == "plan" and doc["name"] == "seed.yaml"
    assert len(doc["nodes"]) == len(plan)
    assert np.allclose(np.array(doc["nodes"])[:, :2], plan.positions)
    assert np.allclose(np.radians(np.array(doc["nodes"])[:, 3]), plan.body_dir, atol=1e-6)
    assert doc["header"].startswith("Seed trajectory plan")


def test_save_unchanged_gives_the_same_bytes(server, folder):
    before = (folder / "seed.yaml").read_bytes()
    st, r = call(server, "POST", "/api/save", {"document": opened(server)})
    assert st == 200 and r["ok"], r
    assert (folder / "seed.yaml").read_bytes() == before


def as_javascript(doc):
    """The document as the page's JavaScript sends it back: one kind of number (4.0 -> 4)."""
    return json.loads(json.dumps(doc), parse_float=lambda t: int(float(t)) if float(t).is_integer() else float(t))


def test_saving_through_the_page_keeps_the_files_number_types(server, folder):
    """The shipped library's metadata has 4.0, 2.0, [-45.0, 45.0]: the page sends them back
    as 4, 2, [-45, 45]; saving the unchanged library (to itself or under a new name) writes the
    file's bytes; a metadata value the page changed is written as the page sent it."""
    before = (folder / "library.yaml").read_bytes()
    doc = as_javascript(opened(server, "library.yaml"))
    assert doc["metadata"]["ga"]["mutation_coefficient"] == 4 and \
        type(doc["metadata"]["ga"]["mutation_coefficient"]) is int
    for name in ("library.yaml", "copy.yaml"):
        st, r = call(server, "POST", "/api/save", {"document": doc, "name": name})
        assert st == 200, r
        assert (folder / name).read_bytes() == before, name
    doc["metadata"]["ga"]["mutation_coefficient"] = 5
    st, r = call(server, "POST", "/api/save", {"document": doc, "name": "changed.yaml"})
    assert st == 200, r
    assert plans.load_library(folder / "changed.yaml").metadata["ga"]["mutation_coefficient"] == 5
    assert b"mutation_coefficient: 5\n" in (folder / "changed.yaml").read_bytes()


def test_edit_and_save_equals_save_plan(server, folder, tmp_path_factory):
    doc = opened(server)
    doc["nodes"][3][2] = 0.5                     # accel
    doc["nodes"][3][3] = -12.345678              # body_dir, deg (rounded as save_plan does)
    doc["nodes"][5][0] += 0.25                   # move a node
    st, r = call(server, "POST", "/api/save", {"document": doc, "name": "edited.yaml"})
    assert st == 200, r
    rows = np.array(doc["nodes"], float)
    plan = plans.TrajectoryPlan(rows[:, :2], rows[:, 2], np.radians(rows[:, 3]), np.radians(rows[:, 4]),
                                doc["metadata"])
    ref = tmp_path_factory.mktemp("ref") / "edited.yaml"
    plans.save_plan(plan, ref, header=doc["header"])
    assert (folder / "edited.yaml").read_bytes() == ref.read_bytes()
    back = plans.load_plan(folder / "edited.yaml")
    assert back.accel[3] == 0.5 and abs(np.degrees(back.body_dir[3]) + 12.3457) < 1e-9


def test_save_as_refuses_to_overwrite_unless_asked(server, folder):
    doc = opened(server)
    st, r = call(server, "POST", "/api/save", {"document": doc, "name": "library.yaml"})
    assert st == 409 and "exists" in r["error"]          # another file of the folder
    st, r = call(server, "POST", "/api/save", {"document": doc, "name": "library.yaml", "overwrite": True})
    assert st == 200 and plans.load(folder / "library.yaml").__class__ is plans.TrajectoryPlan


def test_view_is_the_plans_triangulation_and_interpolation(server, folder):
    doc = opened(server)
    st, v = call(server, "POST", "/api/view", {"document": doc})
    assert st == 200 and v["ok"]
    plan = plans.load_plan(folder / "seed.yaml")
    assert v["triangles"] == plan.triangulation.simplices.tolist()
    f = v["field"]
    k = np.arange(f["nx"] * f["ny"])
    pts = np.stack([f["x0"] + (k % f["nx"]) * f["spacing"], f["y0"] + (k // f["nx"]) * f["spacing"]], axis=1)
    assert pts[:, 0].min() < plan.positions[:, 0].min() and pts[:, 1].max() > plan.positions[:, 1].max()
    q = plan.query(pts)
    assert np.allclose(f["accel"], q.accel, atol=6e-4)
    assert np.allclose(f["body_dir"], np.degrees(q.body_dir), atol=0.06)
    assert np.allclose(f["ball_dir"], np.degrees(q.ball_dir), atol=0.06)


def test_insert_reads_the_interpolation_and_delete(server, folder):
    doc = opened(server)
    st, r = call(server, "POST", "/api/query", {"document": doc, "points": [[-2.3, 4.1]]})
    assert st == 200
    a, b, c = plans.load_plan(folder / "seed.yaml").query_one(-2.3, 4.1)
    assert r["values"][0] == pytest.approx([a, np.degrees(b), np.degrees(c)], abs=1e-4)
    doc["nodes"].append([-2.3, 4.1, *r["values"][0]])
    del doc["nodes"][0]
    st, r = call(server, "POST", "/api/save", {"document": doc})
    assert st == 200, r
    back = plans.load_plan(folder / "seed.yaml")
    assert len(back) == 69 and tuple(back.positions[-1]) == (-2.3, 4.1)


@pytest.mark.parametrize("index, field, value", [(12, 4, 120), (2, 2, 1.5), (7, 3, "abc"), (0, 0, None)])
def test_invalid_value_gives_the_planerror_message_and_is_not_saved(server, folder, index, field, value):
    doc = opened(server)
    doc["nodes"][index][field] = value
    # what load_plan says for a file holding that value
    fdoc = docmod.file_document(doc)
    bad = folder / "bad_copy.yaml"
    bad.write_text(plans.io.dumps(fdoc).replace("bad_copy", "x"))
    with pytest.raises(plans.PlanError) as exc:
        plans.load_plan(bad)
    expected = str(exc.value).replace(str(bad), "seed.yaml")
    st, r = call(server, "POST", "/api/validate", {"document": doc})
    assert st == 200 and not r["ok"] and r["error"]["message"] == expected
    assert r["error"]["node"] == index and r["error"]["field"] == docmod.NODE_KEYS[field]
    st, r = call(server, "POST", "/api/view", {"document": doc})
    assert not r["ok"] and r["error"]["message"] == expected
    before = (folder / "seed.yaml").read_bytes()
    mtime = os.stat(folder / "seed.yaml").st_mtime_ns
    st, r = call(server, "POST", "/api/save", {"document": doc})
    assert st == 422 and r["error"] == expected
    assert (folder / "seed.yaml").read_bytes() == before
    assert os.stat(folder / "seed.yaml").st_mtime_ns == mtime
    assert not [p for p in os.listdir(folder) if p.endswith(".tmp")]


def test_message_example_from_the_readme(server):
    doc = opened(server)
    doc["nodes"][12][4] = 120
    r = call(server, "POST", "/api/validate", {"document": doc})[1]
    assert r["error"]["message"] == "seed.yaml: nodes[12].ball_dir: 120 deg is outside [-90, 90] deg"


def test_new_file_starts_from_the_seed_plan(folder):
    srv = EditorServer(folder / "fresh.yaml", port=0)
    threading.Thread(target=srv.serve_forever, daemon=True).start()
    try:
        doc = opened(srv)
        assert doc["name"] == "fresh.yaml" and len(doc["nodes"]) == 69
        assert not (folder / "fresh.yaml").exists()
        assert call(srv, "POST", "/api/save", {"document": doc})[0] == 200
        assert len(plans.load_plan(folder / "fresh.yaml")) == 69
    finally:
        srv.shutdown()
        srv.server_close()


# ---------------------------------------------------------------- libraries

def test_library_edit_cell_blend_and_save(server, folder, tmp_path_factory):
    doc = opened(server, "library.yaml")
    lib = plans.load_library(folder / "library.yaml")
    assert doc["kind"] == "library" and len(doc["cells"]) == len(lib)
    st, v = call(server, "POST", "/api/view", {"document": doc, "blend": True, "obstacle": [10.0, -5.0]})
    assert v["ok"]
    blended = lib.blend([10.0, -5.0])
    assert np.allclose(np.array(v["nodes"])[:, 2], blended.accel, atol=1e-6)
    doc["cells"][4]["values"][10][0] = 0.25
    st, r = call(server, "POST", "/api/query", {"document": doc, "points": [[1.0, 1.0]], "all_cells": True})
    assert len(r["values"]) == len(lib)
    st, r = call(server, "POST", "/api/save", {"document": doc, "name": "library.yaml"})
    assert st == 200, r
    ref_lib = plans.PlanLibrary(lib.obstacle_positions,
                                [p if i != 4 else p.with_values(np.where(np.arange(len(p)) == 10, 0.25, p.accel),
                                                                p.body_dir, p.ball_dir)
                                 for i, p in enumerate(lib.plans)], lib.metadata)
    ref = tmp_path_factory.mktemp("ref") / "library.yaml"
    plans.save_library(ref_lib, ref, header=doc["header"])
    assert (folder / "library.yaml").read_bytes() == ref.read_bytes()


def test_library_error_names_the_cell(server):
    doc = opened(server, "library.yaml")
    doc["cells"][3]["values"][2][1] = 95
    r = call(server, "POST", "/api/validate", {"document": doc})[1]
    assert r["error"]["message"] == "library.yaml: cells[3].nodes[2].body_dir: 95 deg is outside [-90, 90] deg"
    assert r["error"]["cell"] == 3 and r["error"]["node"] == 2


# ---------------------------------------------------------------- PLAY and replay

def test_play_paper_starts_is_the_simulator(server, folder):
    doc = opened(server)
    st, r = call(server, "POST", "/api/play", {"document": doc, "starts": "paper"})
    assert st == 200, r
    res = Simulator(DribbleSkill(plans.load_plan(folder / "seed.yaml"))).run([0, 0], paper_starts(), record=True)
    assert [x["outcome"] for x in r["rollouts"]] == [
        {1: "success", 2: "lost", 3: "timeout"}[int(o)] for o in res.outcome]
    assert [x["cycles"] for x in r["rollouts"]] == res.cycles.tolist()
    r0 = r["rollouts"][0]
    assert len(r0["self"]) == r0["cycles"] + 1
    assert np.allclose(r0["self"], res.traces["self"][: r0["cycles"] + 1, 0], atol=1e-3)  # obstacle at 0


def test_play_clicked_starts_and_defenders(server):
    doc = opened(server)
    starts = [{"x": -8.0, "y": 2.0, "speed": 0.3}, {"x": -10.0, "y": -1.0}]
    for d in ("simulator", "chaser", "standing"):
        st, r = call(server, "POST", "/api/play", {"document": doc, "starts": starts, "defender": d,
                                                   "obstacle": [20.0, 5.0]})
        assert st == 200 and len(r["rollouts"]) == 2, r
        assert r["rollouts"][0]["start"] == {"x": -8.0, "y": 2.0, "speed": 0.3}
    # the standing defender stays at the origin of the plan frame
    assert np.allclose(r["rollouts"][0]["defender"][-1], [0, 0], atol=1e-6)
    st, r = call(server, "POST", "/api/play", {"document": doc, "defender": "goalkeeper"})
    assert st == 400 and "defender must be one of" in r["error"]
    st, r = call(server, "POST", "/api/play", {"document": doc, "starts": [{"x": "a", "y": 0}]})
    assert st == 400 and "starts[0].x" in r["error"]


def test_replay_of_a_player_trace(server, folder):
    lines = [{"cycle": t, "play_mode": "play_on", "self": [-10 + 0.5 * t, 1.0], "body": 0.0,
              "vel": [0.5, 0], "ball": [-9.5 + 0.5 * t, 1.0], "obstacle": [0.0, 0.0],
              "action": "dribble", "commands": ["(dash 100 0)"]} for t in range(20)]
    (folder / "g.jsonl").write_text("".join(json.dumps(x) + "\n" for x in lines))
    assert call(server, "GET", "/api/files")[1]["traces"] == ["g.jsonl"]
    st, r = call(server, "GET", "/api/replay?name=g.jsonl")
    assert st == 200 and len(r["frames"]) == 20 and r["frames"][3]["self"] == [-8.5, 1.0]
    st, r = call(server, "POST", "/api/replay", {"name": "up.jsonl", "text": '{"cycle": 1}\nnot json\n'})
    assert st == 422 and "line 1" in r["error"]
    st, r = call(server, "POST", "/api/replay", {"name": "up.jsonl", "text": '{"self": [1, 2]}\n{oops\n'})
    assert st == 422 and r["error"].startswith("up.jsonl: line 2: not JSON")


# ---------------------------------------------------------------- refused requests

@pytest.mark.parametrize("name", ["../seed.yaml", "/etc/passwd", "..", "sub/x.yaml", "..%2Fseed.yaml",
                                  ".hidden.yaml", "notes.txt", "C:\\x.yaml"])
def test_refused_paths(server, name):
    import urllib.parse
    st, r = call(server, "GET", "/api/open?name=" + urllib.parse.quote(name, safe="%"))
    assert st == 403, (name, r)
    st, r = call(server, "POST", "/api/save", {"document": opened(server), "name": urllib.parse.unquote(name)})
    assert st == 403, (name, r)


def test_symlink_out_of_the_folder_is_refused(server, folder, tmp_path_factory):
    outside = tmp_path_factory.mktemp("outside") / "secret.yaml"
    shutil.copy(plans.data_path("seed.yaml"), outside)
    (folder / "link.yaml").symlink_to(outside)
    before = outside.read_bytes()
    assert call(server, "GET", "/api/open?name=link.yaml")[0] == 403
    assert call(server, "POST", "/api/save", {"document": opened(server), "name": "link.yaml",
                                              "overwrite": True})[0] == 403
    assert outside.read_bytes() == before
    assert "link.yaml" not in call(server, "GET", "/api/files")[1]["plans"]


def test_missing_file_and_unknown_route(server):
    assert call(server, "GET", "/api/open?name=nothere.yaml")[0] == 404
    st, r = call(server, "GET", "/etc/passwd")
    assert st == 404 and "not found" in r["error"]
    assert call(server, "GET", "/static/../server.py")[0] == 404


def test_other_hosts_and_origins_are_refused(server):
    assert call(server, "GET", "/", headers={"Host": "evil.example:80"})[0] == 403
    st, r = call(server, "GET", "/api/open", headers={"Host": "attacker.test"})
    assert st == 403 and "Host" in r["error"]
    st, r = call(server, "POST", "/api/save", {"document": opened(server)},
                 headers={"Origin": "http://evil.example"})
    assert st == 403 and "origin" in r["error"]
    assert call(server, "GET", "/api/open", headers={"Sec-Fetch-Site": "cross-site"})[0] == 403
    assert call(server, "GET", "/api/open", headers={"Origin": "null"})[0] == 403
    ok = {"Origin": f"http://127.0.0.1:{server.port}", "Sec-Fetch-Site": "same-origin"}
    assert call(server, "GET", "/api/open", headers=ok)[0] == 200
    for m in ("PUT", "DELETE", "OPTIONS"):
        assert call(server, m, "/api/save")[0] == 405


def test_listens_on_loopback_only(server):
    assert server.server_address[0] == "127.0.0.1"


def test_malformed_requests_are_clear_and_leave_the_file(server, folder):
    before = (folder / "seed.yaml").read_bytes()
    cases = [
        (dict(raw=b"{not json", headers={"Content-Type": "application/json"}), 400, "not valid JSON"),
        (dict(raw=b"[1, 2]", headers={"Content-Type": "application/json"}), 400, "JSON object"),
        (dict(raw=b'{"document": 1}', headers={"Content-Type": "text/plain"}), 415, "Content-Type"),
        (dict(body={}), 400, "missing 'document'"),
        (dict(body={"document": {"kind": "poem"}}), 400, "kind must be"),
        (dict(body={"document": {"kind": "plan", "nodes": [[1, 2, 3]]}}), 400, "nodes[0] must be a list of 5"),
        (dict(body={"document": {"kind": "plan", "nodes": "x"}}), 400, "nodes must be a list"),
        (dict(body={"document": {"kind": "plan", "nodes": [[0, 0, 1, 0, 0]] * 3}}), 422, "repeats node"),
        (dict(body={"document": {"kind": "plan", "nodes": [[0, 0, 1, 0, 0], [1, 0, 1, 0, 0]]}}), 422,
         "at least 3 nodes"),
        (dict(body={"document": {"kind": "plan", "metadata": [1], "nodes": [[0, 0, 1, 0, 0]]}}), 422,
         "metadata: must be a mapping"),
        (dict(body={"document": opened(server), "name": 7}), 400, "name must be"),
        (dict(raw=b"\xff\xfe", headers={"Content-Type": "application/json"}), 400, "not valid JSON"),
    ]
    for kw, status, text in cases:
        st, r = call(server, "POST", "/api/save", **kw)
        assert st == status and text in r["error"], (kw, st, r)
    conn = http.client.HTTPConnection("127.0.0.1", server.port, timeout=10)
    conn.putrequest("POST", "/api/save")
    conn.putheader("Content-Type", "application/json")
    conn.putheader("Content-Length", str(10**10))
    conn.endheaders()
    r = conn.getresponse()
    assert r.status == 413 and b"MiB" in r.read()
    conn.close()
    assert (folder / "seed.yaml").read_bytes() == before


# ---------------------------------------------------------------- EVOLVE

def _events(srv, job, timeout=120):
    conn = http.client.HTTPConnection("127.0.0.1", srv.port, timeout=timeout)
    conn.request("GET", f"/api/evolve/{job}/events")
    r = conn.getresponse()
    assert r.status == 200 and r.getheader("Content-Type") == "text/event-stream"
    out, kind = [], "message"
    for raw in r:
        line = raw.decode().rstrip("\n")
        if line.startswith("event: "):
            kind = line[7:]
        elif line.startswith("data: "):
            out.append((kind, json.loads(line[6:])))
            if kind == "end":
                break
            kind = "message"
    conn.close()
    return out


def test_evolve_streams_progress_and_returns_a_plan(server):
    doc = opened(server)
    st, r = call(server, "POST", "/api/evolve", {"document": doc, "generations": 3, "population": 6,
                                                 "fitness": "paper", "obstacle": [0.0, 0.0]})
    assert st == 200, r
    st2, r2 = call(server, "POST", "/api/evolve", {"document": doc, "generations": 3})
    assert st2 == 409 and "still running" in r2["error"]
    ev = _events(server, r["job"])
    gens = [e["generation"] for k, e in ev if k == "message" and "generation" in e]
    assert gens[0] == 0 and gens[-1] == 3
    done = [e for k, e in ev if e.get("done")]
    assert done and len(done[0]["values"]) == 69
    end = ev[-1][1]
    assert ev[-1][0] == "end" and end["state"] == "done"
    # the result is what build_plans' cell evolution gives for that seed and cell
    from offline.editor.evolve_job import run
    ref = run({"plan": doc["nodes"], "obstacle": [0.0, 0.0], "cell": 0, "generations": 3,
               "population": 6, "fitness": "paper"})
    assert done[0]["values"] == ref["values"]
    rows = np.array(doc["nodes"], float)
    rows[:, 2:] = done[0]["values"]
    doc["nodes"] = rows.tolist()
    assert call(server, "POST", "/api/validate", {"document": doc})[1]["ok"]


def test_evolve_bad_settings_and_stop(server):
    doc = opened(server)
    st, r = call(server, "POST", "/api/evolve", {"document": doc, "generations": 0})
    assert st == 400 and "generations" in r["error"]
    st, r = call(server, "POST", "/api/evolve", {"document": doc, "generations": 5, "selection": "lottery"})
    assert st == 400 and "selection" in r["error"]
    st, r = call(server, "POST", "/api/evolve", {"document": doc, "generations": 500, "fitness": "rollout"})
    assert st == 200
    assert call(server, "POST", f"/api/evolve/{r['job']}/stop", {})[0] == 200
    ev = _events(server, r["job"])
    assert ev[-1][1]["state"] in ("stopped", "error")
    assert call(server, "GET", "/api/evolve/nosuchjob")[0] == 404


# ---------------------------------------------------------------- command line

def test_cli_prints_the_url_and_refuses_bad_files(tmp_path):
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    r = subprocess.run([sys.executable, "-m", "offline.editor", str(tmp_path / "x.txt")],
                       capture_output=True, text=True, env=env, timeout=60)
    assert r.returncode == 2 and "ends in .yaml" in r.stderr
    shutil.copy(plans.data_path("seed.yaml"), tmp_path / "p.yaml")
    p = subprocess.Popen([sys.executable, "-m", "offline.editor", str(tmp_path / "p.yaml"), "--port", "0"],
                         stdout=subprocess.PIPE, text=True, env=env)
    try:
        line = p.stdout.readline()
        assert line.startswith("plan editor: http://127.0.0.1:")
        port = int(line.split("http://127.0.0.1:")[1].split("/")[0])
        conn = http.client.HTTPConnection("127.0.0.1", port, timeout=30)
        conn.request("GET", "/")
        resp = conn.getresponse()
        assert resp.status == 200 and b"<canvas id=\"plan\"" in resp.read()
    finally:
        p.terminate()
        p.wait(timeout=30)


def test_opening_a_bad_file_says_what_load_plan_says(server, folder):
    text = (folder / "seed.yaml").read_text().replace("ball_dir: -0.1}", "ball_dir: 120}", 1)
    (folder / "bad.yaml").write_text(text)
    with pytest.raises(plans.PlanError) as exc:
        plans.load_plan(folder / "bad.yaml")
    st, r = call(server, "GET", "/api/open?name=bad.yaml")
    assert st == 422 and r["error"] == str(exc.value).replace(str(folder / "bad.yaml"), "bad.yaml")
    (folder / "bad2.yaml").write_text("format: 1\nkind: plan\nnodes: [\n")
    st, r = call(server, "GET", "/api/open?name=bad2.yaml")
    assert st == 422 and r["error"].startswith("bad2.yaml: not valid YAML at line")
