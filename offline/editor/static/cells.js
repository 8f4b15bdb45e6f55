// A library's cells, read lazily. /api/open?lazy=1 gives a library in plans.save_library's layout
// with cell 0's values only (the others null): the first view does not wait for the whole file
// to be parsed. The page asks /api/cells for the others: the chosen cell at once, all of them in
// the background after the first view, and before anything that needs them all (blend, insert,
// delete, save). A cell never edited holds the file's values, so a document restored by undo
// from before a cell arrived gets them too (fill).
"use strict";
window.LibraryCells = function (api, currentDoc, onFill) {
  const BATCH = 5;
  let file = {}, inflight = {}, token = null, failed = null, generation = 0;
  const self = { fetches: [] };          // the index lists asked for (tests, the benchmark)

  function missing(doc = currentDoc()) {
    if (!doc || doc.kind !== "library") return [];
    return doc.cells.map((c, i) => (c.values ? -1 : i)).filter((i) => i >= 0);
  }
  function fill(doc) {
    if (!doc || doc.kind !== "library") return;
    doc.cells.forEach((c, i) => { if (!c.values && file[i]) c.values = file[i].map((v) => v.slice()); });
  }
  function opened(cellsToken) {     // a document was opened: forget the last one's cells
    generation++; file = {}; inflight = {}; failed = null; token = cellsToken || null;
    self.fetches = [];
  }
  function fetch(list) {            // resolves when the cells of `list` are in the document
    if (failed) return Promise.reject(new Error(failed));
    const gen = generation, want = list.filter((i) => !file[i] && !inflight[i]);
    if (want.length) {
      const p = api("GET", `/api/cells?token=${token}&cells=${want.join(",")}`).then((r) => {
        if (gen !== generation) return;
        for (const [k, v] of Object.entries(r.values)) file[k] = v;
        fill(currentDoc());
        onFill();
      }, (e) => {
        if (gen === generation) failed = e.message;      // e.g. a cell's PlanError message
        throw e;
      });
      for (const i of want) inflight[i] = p;
      self.fetches.push(want);
    }
    return Promise.all(list.map((i) => inflight[i])).then(() => {
      if (gen !== generation) throw new Error("another file was opened");
    });
  }
  async function all() {            // every cell, BATCH at a time (a chosen cell goes between)
    const miss = missing();
    for (let k = 0; k < miss.length; k += BATCH) await fetch(miss.slice(k, k + BATCH));
  }
  return Object.assign(self, { missing, fill, opened, fetch, all });
};
