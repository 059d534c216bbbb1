"""Models of our own, one or more per feature, against the traces Lisp ACT-R 7.27 printed for
them (tests/data/reference/README.md says how): firings, retrievals and their times, failures,
output, event for event — noisy ones too, with `:seed` set in the model.
"""
from __future__ import annotations

from pathlib import Path

import pytest

from runtime.cli import main

REFERENCE = Path(__file__).resolve().parents[2] / "tests" / "data" / "reference"

# model → what it shows
MODELS = {
    "start_without_event": "a goal set by set-buffer-chunk (no event): the reset's conflict resolution at 0 starts it",
    "noise_retrieval": "transient and permanent activation noise, chunks of two slot signatures",
    "noise_utility": "utility noise, a production below :ut",
    "randomize_time": ":randomize-time with :vpft and :vidt, with utility noise",
    "randomize_voice": ":randomize-time with the vocal module's preparation and the aural module's detect "
                       "delays and encoding, with :vpft",
    "partial_negated": "partial matching with a negated slot test, with activation noise",
    "er_ties": ":er t among equal chunks and equal productions",
    "er_ties_noesc": ":er t without :esc (exact matching: no activations)",
    "initial_utility": ":iu, spp :u and :reward, utility learning",
    "reward_without_ul": "spp :reward refused without :ul, with ACT-R's warning",
    "goal_requests": "*goal> and *imaginal> modification requests, @goal> chunk, @imaginal> spec, "
                     "the implicit ?buffer> state free of a request",
    "output_forms": "!output! forms (quoted data too), !eval!, !bind!, !safe-eval!, !safe-bind!, !stop!; "
                    "variables used only by !output!",
    "retrieval_requests": ":recently-retrieved nil/t/reset, :rt-value, :mp-value, declarative finsts, "
                          "?retrieval> state/buffer/error/recently-retrieved queries",
    "base_levels": ":bll with :ol nil, :blc, :lf, :le, set-base-levels, references by merging",
    "base_levels_ol2": ":bll with :ol 2",
    "spreading": ":mas from :ga and :imaginal-activation, :nsji t, with noise",
    "spreading_warn": ":nsji warn: negative Sji as 0, with ACT-R's warning",
    "procedural_params": ":dat, spp :at, :do-not-harvest, :ul, :alpha, trigger-reward from !eval!, :reward, "
                         ":egs, chunk-type defaults and :include",
    "lhs_tests": "slot tests = - < > <= >= against constants and variables, - slot nil, buffer queries, "
                 "+goal>",
    "ties": "equal utilities without :er: the production tested last",
    "noise_recent": "activation noise among recently retrieved chunks (finst order)",
    "noise_recent_partial": "… under partial matching",
    "partial_similarity": "partial matching with :ms and :md of the model's own",
    "compile_count": "production compilation (:epl, :pct): goal and retrieval styles, a retrieved chunk "
                     "instantiated, productions made again (utility learned from the first parent), a pair "
                     "the retrieval style forbids",
    "compile_goal": "production compilation's other outcomes: a user's production made again, productions "
                    "invalid for compilation, :tt, a cleared buffer, !stop! first, a query kept",
    "compile_requests": "production compilation of +goal> and *goal> requests, a retrieval harvested and "
                        "requested again, an unharvested retrieval buffer, the goal's buffer variable",
    "compile_imaginal": "production compilation of the imaginal style (+imaginal>, =imaginal>, *imaginal>, "
                        "-imaginal>), paired associates with rewards, compiled productions firing",
    "compile_manual": "production compilation of the motor style on the manual buffer: requests composed "
                      "with the next step, a state-free query after a request preventing it",
    "compile_voice": "production compilation of the perceptual (aural, aural-location) and motor (vocal) styles",
    "compile_edges": "production compilation: an indirect request (invalid), retrieval modifications "
                     "(a style's reason in each direction), the buffer's variable in an action",
    "compile_noise": "production compilation with utility and activation noise (seeded), :nu, :alpha",
    "compile_vision": "production compilation of the perceptual style with the visual and visual-location buffers, "
                      "with utility learning and noise (seeded)",
    "chunk_names": "chunks by name alone: define-chunks and add-dm of bare names, an empty retrieval request",
    "var_slots": "slot names given by variables (dynamic pattern matching): bound in one buffer, tested in another "
                 "and in the same buffer, a negated test, a modification and requests naming their slots so",
    "var_slots_negated": "var_slots with a goal naming another value: a negated test of a slot a variable names",
    "var_slots_extend": "slots variables name that no chunk has yet: EXTEND-BUFFER-CHUNK for a modification, a "
                        "modification request and an overwrite, a request extending them unseen; :cst with the "
                        "slot names instantiated",
    "compile_safe": "production compilation of !safe-eval! and !safe-bind!: a first production's !safe-bind! "
                    "action made its value, the second's carried over, two !safe-bind! conditions computing the "
                    "same made one, renamed variables, composed productions composed again",
    "ppm": ":ppm, partial matching of productions: a constant and a bound variable's value matched by similarity, "
           "the mismatch penalty in the utility, :cst showing [wanted, found, similarity]",
    "act_trace": ":act t: each chunk's base-level (learned, :ol nil), spreading from the goal, partial matching "
                 "and seeded noise, as ACT-R prints them in single floats",
    "act_low": ":act low: only each chunk's activation and the chunk chosen",
    "act_exact": ":act t under exact matching: chunks that match and do not, recently retrieved chunks removed, "
                 "set-base-levels and :blc base levels, a failure below :rt",
    "act_exact_medium": ":act medium: act_exact without the chunks that do not match and the removed ones",
    "act_recent": ":act t with :recently-retrieved nil, then t: the chunks set aside, only the marked one considered",
    "first_resolution": "the first conflict resolution comes with the reset: a model whose buffers all start "
                        "empty resolves once at 0",
    "dynamic_slots": "a slot no chunk-type declares, added by a modification, with ACT-R's warning",
    "vis_merge": "a location merged into memory and attended again finds the newer feature (ACT-R's merged chunk "
                  "extensions) with no random draw, seeded retrievals after it",
    "conflict_set": ":cst: each matching production instantiated, its noisy utility and :u; requests, queries, "
                     "modifiers, strings, !bind!, !eval!, !output!, a chunk request, a clear",
    "compile_window": "production compilation with the visual, visual-location and manual buffers: an experiment "
                      "window's words read, keys retrieved and pressed, compiled productions firing",
    "utility_trace": ":ult: rewards from productions and trigger-reward, a fixed utility skipped, a non-numeric "
                     "reward; utilities learned in single floats",
    "agi_button": "an experiment window from a model file: text and a button (its action a defun), install-device "
                  "of the window with :needs-mouse, the model reading, moving the mouse and clicking, the window "
                  "cleared by the action",
    "model_calls": "install-device called among a model's commands, a manual request written isa press-key",
    "schedule_event": "schedule-event in a model: a function with :params, :module, :priority (a number, :max), "
                      ":details, :output levels and nil, :time-in-ms",
    "sim_hook": ":sim-hook (a function of the model's) and :cache-sim-hook-results in a partial-matching retrieval",
    "buffer_commands": "set-buffer-chunk and goal-focus-fct with chunks made on the spot (define-chunks, a spec), "
                       "declare-buffer-usage, goal-focus of a name that is no chunk (ACT-R's warning)",
    "vis_find": "vision: features added, the visual-location buffer stuffed and unstuffed, screen-x highest, "
                "kind and color, move-attention and the objects that enter the visual buffer",
    "vis_constraints": "visual-location requests: < > <= >= - on coordinates, lowest/highest, value, kind, color, "
                       "width, size, distance, :attended nil/t/new, current, :nearest current/current-y/a chunk/"
                       "clockwise about :center, a failure; ties broken by the seed",
    "manual_keys": "the manual module on the virtual keyboard: press-key for each hand and finger (punch, "
                   "peck-recoil), features re-used, punch, peck, peck-recoil, point-hand-at-key, hand-to-home, "
                   "output-key",
    "manual_mouse": "hand-to-mouse, move-cursor to location chunks (Fitts's law, approach width), features "
                    "re-used, click-mouse, a move to where the cursor is (aborted), hand-to-home",
    "manual_states": "jamming, prepare and execute, clear, processor / execution / last-command queries, "
                     "the motor timing parameters, an unknown key and command",
    "manual_hands": "set-hand-location-fct, start-hand-at-key, start-hand-at-mouse at the file's top level, "
                    "press-key off the home row and off the keyboard, point-hand-at-key with standard offsets, "
                    "a peck's moved finger, hand-to-home already home, a click and a cursor move on the wrong "
                    "device, a prepared peck executed twice",
    "speech_clear": "the vocal module's clear while preparing (no jam) and when free, as the manual module's",
    "manual_detail": "the manual module's events at :trace-detail medium, strokes on no device "
                     "(MOTOR-ACTION-PERFORMED), press-key without a keyboard",
    "manual_keypad": "start-hand-at-keypad, the keypad's keys, hand-to-home and hand-to-keypad",
    "manual_last_command": "an invalid command and a request missing a feature: Lisp's warnings, and still "
                           "the last command",
    "manual_noise": ":randomize-time with the manual module, :cursor-noise and :incremental-mouse-moves (seeded)",
    "vis_attend": "vision: :visual-num-finsts running out, re-encoding when the attended feature changes and "
                  "when it goes away (state error), a scene change, +visual> cmd clear, state and last-command "
                  "queries, visicon commands from !eval! and a top-level form",
    "vis_track": "vision: start-tracking, the tracked feature moved (both buffers follow it), the module busy "
                 "while tracking, the tracked feature deleted (tracking fails, state error)",
    "vis_lock": "vision: a production with a +visual> request holds the display from its selection to its request "
                "(ACT-R's module warning)",
    "vis_more": "vision: a stuffing tie broken by the seed, :nearest counterclockwise/current-x/current-distance, "
                "lowest over features lacking the slot, a feature's own :x-slot, attention on a location near a "
                "feature, scene-change-value, clear-scene-change, clear-all-finsts, a finst expiring",
    "vis_isa": "vision: requests in the isa style (isa move-attention, isa set-visloc-default)",
    "vis_stuff": "vision: set-visloc-default (command and request), :overstuff-visual-location, "
                 ":unstuff-visual-location after a time, re-encoding when a feature appears where attention rests, "
                 ":auto-attend, assign-finst, :randomize-time on the attention latency (seeded)",
    "retrieval_defaults": "retrieval requests isa a chunk-type with default slot values (inherited too): the "
                          "defaults requested, replaced by a test of the slot, kept beside a negated one",
    "compile_ult": "production compilation with :ult: a production made again pulled towards its first parent's "
                   "utility, traced as Lisp traces it",
    "condition_defaults": "conditions isa a chunk-type with default slot values (inherited): the defaults tested, "
                          "replaced by a test of the slot, kept beside a negated one",
    "utility_alpha": "utility learning's α·(R − U) as a product of single floats (the default :alpha 0.2)",
    "cst_requests": ":cst prints an isa request with the defaults its type gives (vision's move-attention, the "
                    "manual module's move-cursor and click-mouse, a retrieval's chunk-type)",
    "imaginal_action": "the imaginal-action buffer: simple actions giving a chunk, nothing (the error state) and a "
                       "chunk's spec (the module left busy, as in Lisp), a generic action naming set-imaginal-free",
    "vis_merge_scene": "vision: a cleared location copy merged into an equal one of a deleted scene stands for the "
                       "new feature, so attending it chooses no twin at random (seeded draws after it)",
}
NOISY = ["vis_merge", "conflict_set", "vis_constraints", "manual_noise", "compile_noise", "noise_retrieval", "noise_utility", "randomize_time", "randomize_voice", "partial_negated", "er_ties", "er_ties_noesc", "noise_recent", "vis_more", "compile_vision", "vis_attend", "vis_stuff", "vis_merge_scene",
         "noise_recent_partial", "spreading", "procedural_params"]


def run(capsys, name: str, *extra: str) -> tuple[int, str, str]:
    status = main(["run", str(REFERENCE / f"{name}.lisp"), "--time", "20", "--trace", "actr", *extra])
    out, err = capsys.readouterr()
    return status, out, err


@pytest.mark.parametrize("name", sorted(MODELS))
def test_model_matches_lisp_actr_line_for_line(capsys, name):
    status, out, err = run(capsys, name)
    assert (status, err) == (0, "")
    assert out.splitlines() == (REFERENCE / f"{name}.trace").read_text().splitlines()


@pytest.mark.parametrize("name", NOISY)
def test_the_models_seed_not_the_runs_decides(capsys, name):
    # `sgp :seed` in the model reseeds the generator, as in ACT-R: --seed makes no difference
    _, out, _ = run(capsys, name, "--seed", "77")
    assert out.splitlines() == (REFERENCE / f"{name}.trace").read_text().splitlines()


def test_another_seed_gives_another_trace(tmp_path, capsys):
    source = tmp_path / "m.lisp"
    source.write_text((REFERENCE / "noise_retrieval.lisp").read_text().replace(":seed (42 0)", ":seed (43 0)"))
    main(["run", str(source), "--time", "20", "--trace", "actr"])
    out, _ = capsys.readouterr()
    assert out.splitlines() != (REFERENCE / "noise_retrieval.trace").read_text().splitlines()
