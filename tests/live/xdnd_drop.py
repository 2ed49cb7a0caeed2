#!/usr/bin/python3
"""A minimal XDND (version 5) drag source: drops a file on an X window the way a file
manager does, so the cockpit's drop handling is exercised through SDL's real X11 path.

usage: /usr/bin/python3 xdnd_drop.py WINDOW_ID FILE [--timeout SECONDS]
Exit 0 when the target sends XdndFinished (accepted); 2 bad target, 3 timeout, 4 drop
refused, 5 finished but not accepted, 6 the file was never asked for.
Needs python3-xlib (Debian). Protocol: https://freedesktop.org/wiki/Specifications/XDND/
"""
import argparse
import os
import select
import sys
import time
import urllib.parse

from Xlib import X, Xatom, display, protocol


def log(msg):
    print(f"[xdnd] {msg}", flush=True)


def fail(msg, code=2):
    print(f"[xdnd] ERROR: {msg}", file=sys.stderr, flush=True)
    sys.exit(code)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("window", help="target X window id (decimal or 0x hex)")
    ap.add_argument("file", help="file path to drop")
    ap.add_argument("--timeout", type=float, default=5.0)
    args = ap.parse_args()

    path = os.path.abspath(args.file)
    uri_list = ("file://" + urllib.parse.quote(path) + "\r\n").encode()

    d = display.Display()
    root = d.screen().root
    A = lambda name: d.intern_atom(name)
    XdndAware, XdndEnter, XdndPosition, XdndStatus, XdndDrop, XdndFinished, \
        XdndLeave, XdndSelection, XdndActionCopy, URI_LIST, TARGETS = (
            A(n) for n in ("XdndAware", "XdndEnter", "XdndPosition", "XdndStatus",
                           "XdndDrop", "XdndFinished", "XdndLeave", "XdndSelection",
                           "XdndActionCopy", "text/uri-list", "TARGETS"))

    # --- find the XdndAware window: the given one or an ancestor/descendant ---
    target = d.create_resource_object("window", int(args.window, 0))

    def aware_version(w):
        p = w.get_full_property(XdndAware, Xatom.ATOM)
        return int(p.value[0]) if p and len(p.value) else None

    ver = aware_version(target)
    if ver is None:
        # try children (e.g. a toolkit's inner window)
        stack = list(target.query_tree().children)
        while stack and ver is None:
            w = stack.pop()
            v = aware_version(w)
            if v is not None:
                target, ver = w, v
            else:
                stack.extend(w.query_tree().children)
    if ver is None:
        fail(f"window {args.window} (and its children) has no XdndAware property")
    version = min(5, ver)
    log(f"target 0x{target.id:x} XdndAware version {ver} -> using version {version}")

    # --- drop point: centre of the target, in root coordinates ---
    geom = target.get_geometry()
    tc = target.translate_coords(root, 0, 0)  # target origin relative to root (negated)
    rx, ry = -tc.x + geom.width // 2, -tc.y + geom.height // 2
    log(f"target geometry {geom.width}x{geom.height}, drop point root ({rx},{ry})")

    # --- source window (never mapped) + a real server timestamp ---
    src = root.create_window(-10, -10, 1, 1, 0, X.CopyFromParent,
                             event_mask=X.PropertyChangeMask)
    src.change_property(A("_XDND_TS"), Xatom.STRING, 8, b"t")
    d.flush()
    ts = X.CurrentTime
    deadline = time.time() + 2
    while time.time() < deadline:
        e = d.next_event()
        if e.type == X.PropertyNotify:
            ts = e.time
            break
    log(f"source window 0x{src.id:x}, server time {ts}")

    src.set_selection_owner(XdndSelection, ts)
    d.flush()
    if d.get_selection_owner(XdndSelection).id != src.id:
        fail("could not take ownership of XdndSelection")
    log("own XdndSelection")

    def send(msg_type, data):
        ev = protocol.event.ClientMessage(window=target, client_type=msg_type,
                                          data=(32, (data + [0] * 5)[:5]))
        target.send_event(ev, event_mask=0, propagate=False)
        d.flush()

    def wait_for(pred, what):
        """Pump events (answering selection requests) until pred(ev) is true."""
        end = time.time() + args.timeout
        while True:
            while d.pending_events():
                ev = d.next_event()
                if handle_selection(ev):
                    continue
                if pred(ev):
                    return ev
            left = end - time.time()
            if left <= 0:
                send(XdndLeave, [src.id, 0])
                fail(f"timeout ({args.timeout}s) waiting for {what}", 3)
            select.select([d.fileno()], [], [], left)

    state = {"served": 0}

    def handle_selection(ev):
        if ev.type != X.SelectionRequest:
            return False
        req = ev.requestor
        prop = ev.property if ev.property != X.NONE else ev.target
        tname = d.get_atom_name(ev.target)
        log(f"SelectionRequest from 0x{req.id:x}: selection={d.get_atom_name(ev.selection)} "
            f"target={tname} property={d.get_atom_name(prop)}")
        if ev.selection == XdndSelection and ev.target == URI_LIST:
            req.change_property(prop, ev.target, 8, uri_list)
            log(f"  -> set property to {uri_list!r}")
            state["served"] += 1
        elif ev.selection == XdndSelection and ev.target == TARGETS:
            req.change_property(prop, Xatom.ATOM, 32, [URI_LIST, TARGETS])
        else:
            prop = X.NONE
            log("  -> refused")
        notify = protocol.event.SelectionNotify(time=ev.time, requestor=req,
                                                selection=ev.selection,
                                                target=ev.target, property=prop)
        req.send_event(notify, event_mask=0, propagate=False)
        d.flush()
        return True

    def is_cm(ev, t):
        return ev.type == X.ClientMessage and ev.client_type == t

    # --- XdndEnter ---
    send(XdndEnter, [src.id, version << 24, URI_LIST, 0, 0])
    log("sent XdndEnter (type text/uri-list)")

    # --- XdndPosition -> XdndStatus ---
    send(XdndPosition, [src.id, 0, (rx << 16) | ry, ts, XdndActionCopy])
    log(f"sent XdndPosition ({rx},{ry}) action XdndActionCopy")
    st = wait_for(lambda e: is_cm(e, XdndStatus), "XdndStatus")
    l = st.data[1]
    accept = bool(l[1] & 1)
    act = d.get_atom_name(l[4]) if l[4] else "None"
    log(f"got XdndStatus from 0x{l[0]:x}: accept={accept} action={act}")
    if not accept:
        send(XdndLeave, [src.id, 0])
        log("sent XdndLeave")
        fail("target rejected the drop (XdndStatus accept bit clear)", 4)

    # --- XdndDrop -> SelectionRequest -> XdndFinished ---
    send(XdndDrop, [src.id, 0, ts])
    log("sent XdndDrop")
    fin = wait_for(lambda e: is_cm(e, XdndFinished), "XdndFinished")
    l = fin.data[1]
    ok = bool(l[1] & 1) if version >= 5 else True
    act = d.get_atom_name(l[2]) if l[2] else "None"
    log(f"got XdndFinished from 0x{l[0]:x}: accepted={ok} action={act} "
        f"(selection served {state['served']}x)")
    src.destroy()
    d.close()
    if not ok:
        fail("target reported the drop as not accepted", 5)
    if state["served"] == 0:
        fail("XdndFinished arrived but the selection was never requested", 6)
    log("drop OK")
    return 0


if __name__ == "__main__":
    sys.exit(main())
