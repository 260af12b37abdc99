#!/usr/bin/env python3
"""An independent implementation of the SSMap think-tick semantics (docs/behaviour.md),
written from the specification alone, compared tick by tick with `kage fsm` on seeded random
tables and sense traces. Usage: reference_fsm.py KAGE_BINARY [CASES]"""

import json
import os
import random
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

SENSES = ["SensePlayerDead", "SenseSeePlayer", "SenseHearPlayer", "SenseFellowAgents", "SensePlayerNear",
          "SensePlayerFar", "SenseTimedAlertTooLong", "SenseAgentAstray", "SenseAgentLowHealth",
          "SenseAgentZeroHealth", "SensePlayerIdle", "SenseAgentThreatened", "SenseObstacle", "SenseAttackDone",
          "SenseSecAttacked", "SensePriAttacked", "SensePounced", "SenseFaintTooLong", "SensePlayerFacingAgent",
          "SenseInPlayerRange"]
STATES = ["StateIdle", "StatePatrol", "StateTimedAlert", "StateAlert", "StateHunt", "StateFight", "StateFlee",
          "StateAttack", "StateBlock", "StateRecoil", "StateFaint", "StateDead", "StateGotCut"]


def read_table(path):
    root = ET.parse(path).getroot()
    table = {"name": root.get("name") or os.path.splitext(os.path.basename(path))[0],
             "defaults": (root.get("defaults") or "").split(), "entries": {}, "switches": {}}
    for state in root.findall("state"):
        if state.get("table"):
            table["switches"][state.get("name")] = state.get("table")
        else:
            table["entries"][state.get("name")] = [(p.get("sense"), p.get("react")) for p in state.findall("pair")]
    return table


def sense_true(sense, values):
    if sense == "Default":
        return True
    if sense.startswith("not_"):
        return not values.get(sense[4:], False)
    return values.get(sense, False)


def run(tables, start_table, default_state, rows):
    """Returns (states after each tick, transitions)."""
    home = (start_table, default_state)
    current, previous = home, None
    states, transitions = [], []
    for tick, values in enumerate(rows, start=1):
        tick_table = current[0]
        entry_state = current[1]

        def react(reaction, entry, sense):
            nonlocal current, previous
            table = tables[current[0]]
            if reaction == "DoNothing":
                return
            if reaction in table["switches"]:
                target = tables[table["switches"][reaction]]
                previous, current = current, (target["name"], target["defaults"][0])
            else:
                if reaction == "StatePrevious":
                    if previous is None:
                        return
                    target = previous
                elif reaction == "StateDefault":
                    target = home
                else:
                    target = (current[0], reaction)
                if target == current:
                    return
                previous, current = current, target
            transitions.append({"tick": tick, "from": previous[1], "to": current[1], "entry": entry, "sense": sense})

        for entry in (entry_state, "StateGlobal"):
            for sense, reaction in tables[tick_table]["entries"].get(entry, []):
                if sense_true(sense, values):
                    react(reaction, entry, sense)
                    break
        states.append(current[1])
    return states, transitions


def random_table(rng, name, states, switch_to=None, with_global=True):
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             '<SSMap name="%s" defaults="%s">' % (name, " ".join(rng.sample(states, min(2, len(states)))))]
    senses = rng.sample(SENSES, 5)
    reactions = states + ["StatePrevious", "StateDefault", "DoNothing"] + (["StateDesperateSM"] if switch_to else [])
    entries = list(states) + (["StateGlobal"] if with_global else [])
    for state in entries:
        lines.append('    <state name="%s">' % state)
        for _ in range(rng.randint(0, 4)):
            sense = rng.choice(senses + ["Default"])
            if sense != "Default" and rng.random() < 0.3:
                sense = "not_" + sense
            lines.append('        <pair sense="%s" react="%s"/>' % (sense, rng.choice(reactions)))
        lines.append('    </state>')
    if switch_to:
        lines.append('    <state name="StateDesperateSM" table="%s"/>' % switch_to)
    lines.append('</SSMap>')
    return "\n".join(lines) + "\n", senses


def main():
    kage = sys.argv[1]
    cases = int(sys.argv[2]) if len(sys.argv) > 2 else 300
    rng = random.Random(20261212)
    failures = 0
    work = tempfile.mkdtemp(prefix="kage-fsm-reference-")
    for case in range(cases):
        with_switch = case % 3 == 0
        main_states = rng.sample(STATES, rng.randint(2, 6))
        files = {}
        main_text, senses = random_table(rng, "Main", main_states, "Other" if with_switch else None,
                                         with_global=not with_switch)
        files["Main"] = os.path.join(work, "Main.ssmap")
        open(files["Main"], "w").write(main_text)
        if with_switch:
            other_text, more = random_table(rng, "Other", rng.sample(STATES, rng.randint(2, 5)), None, with_global=False)
            files["Other"] = os.path.join(work, "Other.ssmap")
            open(files["Other"], "w").write(other_text)
            senses = sorted(set(senses + more))
        columns = rng.sample(senses, min(len(senses), rng.randint(1, 6)))
        rows = [{c: rng.random() < 0.4 for c in columns} for _ in range(rng.randint(1, 40))]
        trace = os.path.join(work, "trace.csv")
        with open(trace, "w", newline="") as out:
            out.write(",".join(columns) + ("\r\n" if case % 2 else "\n"))
            for row in rows:
                out.write(",".join("1" if row[c] else "0" for c in columns) + "\n")
                if case % 5 == 0:
                    out.write("\n")  # blank lines are accepted
        tables = {name: read_table(path) for name, path in files.items()}
        default = tables["Main"]["defaults"][0]
        expected_states, expected_transitions = run(tables, "Main", default, rows)
        table_args = ["--table", "Other=" + files["Other"]] if with_switch else []
        csv = subprocess.run([kage, "fsm", files["Main"], "--senses", trace] + table_args,
                             capture_output=True, text=True, timeout=60)
        jsonl = subprocess.run([kage, "fsm", files["Main"], "--senses", trace, "--format", "jsonl"] + table_args,
                               capture_output=True, text=True, timeout=60)
        if csv.returncode != 0 or jsonl.returncode != 0:
            print("case %d: kage fsm failed (%d/%d): %s%s" % (case, csv.returncode, jsonl.returncode, csv.stderr,
                                                             jsonl.stderr))
            print(main_text)
            failures += 1
            continue
        lines = csv.stdout.strip().splitlines()
        got_states = [line.split(",")[1] for line in lines[1:]]
        got_transitions = [json.loads(line) for line in jsonl.stdout.strip().splitlines() if line.strip()]
        got_transitions = [{k: t[k] for k in ("tick", "from", "to", "entry", "sense")} for t in got_transitions]
        if lines[0] != "tick,state" or got_states != expected_states or got_transitions != expected_transitions:
            failures += 1
            if failures <= 3:
                print("case %d differs" % case)
                print(main_text)
                if with_switch:
                    print(open(files["Other"]).read())
                print("trace:", open(trace).read())
                print("expected:", expected_states, expected_transitions)
                print("kage fsm:", got_states, got_transitions)
    print("%d passed, %d failed" % (cases - failures, failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
