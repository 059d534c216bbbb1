"""What every model has without declaring it: ACT-R 7's buffers, their queries, the chunk-types
the modules use, and the names of the parameters `sgp` and `spp` accept."""
from __future__ import annotations

from dsl.forms import MODEL_CALLS
from ruletables.lisp_forms import MODEL_COMMANDS
from ruletables.vision_types import TYPES as VISION_TYPES, type_slots

MODEL_CALLS.update(MODEL_COMMANDS)

# buffer → the queries (?buffer> NAME value) it answers, with their legal values (None = any).
_STATE = ("FREE", "BUSY", "ERROR")
_BUFFER = ("EMPTY", "FULL", "REQUESTED", "UNREQUESTED", "FAILURE")
_COMMON = {"STATE": _STATE, "BUFFER": _BUFFER, "ERROR": (True, None)}
BUFFERS: dict[str, dict[str, tuple | None]] = {
    "GOAL": dict(_COMMON),
    "RETRIEVAL": {**_COMMON, "RECENTLY-RETRIEVED": (True, None)},
    "IMAGINAL": dict(_COMMON),
    "IMAGINAL-ACTION": dict(_COMMON),
    "AURAL-LOCATION": {**_COMMON, "ATTENDED": (True, None)},
    "AURAL": dict(_COMMON),
    "VISUAL-LOCATION": {**_COMMON, "ATTENDED": (True, None, "NEW")},
    "VISUAL": {**_COMMON, "SCENE-CHANGE": (True, None), "SCENE-CHANGE-VALUE": None, "MODALITY": _STATE,
               "PREPARATION": _STATE, "EXECUTION": _STATE, "PROCESSOR": _STATE, "LAST-COMMAND": None},
    "VOCAL": {**_COMMON, "PREPARATION": _STATE, "PROCESSOR": _STATE, "EXECUTION": _STATE,
              "LAST-COMMAND": None},
    "MOTOR": {**_COMMON, "ARM": None},
    "MANUAL": {**_COMMON, "MODALITY": _STATE, "PREPARATION": _STATE, "PROCESSOR": _STATE, "EXECUTION": _STATE,
               "LAST-COMMAND": None},
}

# chunk-type → slots, for the chunk-types the modules create or accept in requests.
CHUNK_TYPES: dict[str, tuple[str, ...]] = {
    "CHUNK": (),
    "AUDIO-EVENT": ("ONSET", "OFFSET", "PITCH", "KIND", "LOCATION", "ID"),
    "SOUND": ("KIND", "CONTENT", "EVENT"),
    "SPEAK": ("CMD", "STRING"),
    "SUBVOCALIZE": ("CMD", "STRING"),
    "VOCAL-COMMAND": ("CMD", "STRING"),
    "MOTOR-ACTION": ("CMD", "VERB", "OBJECT", "ARM", "RELATION", "ANCHOR"),
    "MOTOR-RESULT": ("CMD", "STATUS", "CAUSE", "REASON", "ARM", "OBJECT", "BASE"),
    **{name: type_slots(name) for name in VISION_TYPES},
    # the manual module's requests, as ACT-R 7.27 defines their chunk-types
    "MOTOR-COMMAND": ("CMD",),
    "PRESS-KEY": ("CMD", "KEY"),
    "PUNCH": ("CMD", "HAND", "FINGER"),
    "PECK": ("CMD", "HAND", "FINGER", "R", "THETA"),
    "PECK-RECOIL": ("CMD", "HAND", "FINGER", "R", "THETA"),
    "POINT-HAND-AT-KEY": ("CMD", "HAND", "TO-KEY", "OFFSETS"),
    "HAND-TO-HOME": ("CMD", "HAND"),
    "HAND-TO-MOUSE": ("CMD",),
    "HAND-TO-KEYPAD": ("CMD",),
    "MOVE-CURSOR": ("CMD", "OBJECT", "LOC", "HAND"),
    "CLICK-MOUSE": ("CMD",),
    "EXECUTE": ("CMD",),
    "PREPARE": ("CMD", "STYLE", "HAND", "FINGER", "R", "THETA"),
    # the imaginal-action buffer's requests
    "GENERIC-ACTION": ("ACTION", "SLOTS", "RESULT"),
    "SIMPLE-ACTION": ("ACTION", "SLOTS", "SIMPLE"),
}

# Slots a request to each buffer takes when it names no chunk-type (ACT-R 7 style).
REQUEST_SLOTS: dict[str, tuple[str, ...]] = {
    "AURAL": ("EVENT", "CMD"),
    "AURAL-LOCATION": CHUNK_TYPES["AUDIO-EVENT"] + (":ATTENDED",),
    "VOCAL": ("CMD", "STRING"),
    "MOTOR": CHUNK_TYPES["MOTOR-ACTION"],
    "VISUAL-LOCATION": CHUNK_TYPES["VISUAL-LOCATION"] + ("SET-VISLOC-DEFAULT",),
    "VISUAL": ("CMD", "SCREEN-POS", "SCALE", "OBJECT", "LOCATION", "CLEAR"),
    "MANUAL": ("CMD", "KEY", "HAND", "FINGER", "R", "THETA", "LOC", "OBJECT", "TO-KEY", "OFFSETS", "STYLE", "CLEAR"),
    "IMAGINAL-ACTION": ("ACTION", "SLOTS", "SIMPLE"),
}

# The buffers of modules whose times ACT-R varies with :randomize-time and this project does not.
UNRANDOMIZED_BUFFERS: frozenset[str] = frozenset({"MOTOR"})

# The buffers production compilation composes (ACT-R's goal, imaginal, retrieval, perceptual
# and motor styles).
COMPILED_BUFFERS: frozenset[str] = frozenset({"GOAL", "IMAGINAL", "RETRIEVAL", "AURAL", "AURAL-LOCATION", "VOCAL",
                                              "VISUAL", "VISUAL-LOCATION", "MANUAL"})

# The buffers whose modules take modification requests (*buffer>), as in ACT-R 7.27.
MOD_REQUEST_BUFFERS: tuple[str, ...] = ("GOAL", "IMAGINAL")

# Request parameters (slot names that start with a colon).
REQUEST_PARAMETERS: dict[str, tuple[str, ...]] = {
    "RETRIEVAL": (":RECENTLY-RETRIEVED", ":MP-VALUE", ":RT-VALUE"),
    "AURAL-LOCATION": (":ATTENDED",),
    "VISUAL-LOCATION": (":ATTENDED", ":NEAREST", ":CENTER"),
}

# The parameters a feature of add-visicon-features may carry (its own location slots).
FEATURE_PARAMETERS: tuple[str, ...] = (":X-SLOT", ":Y-SLOT", ":Z-SLOT")

SGP_PARAMETERS: frozenset[str] = frozenset(
    ":" + name for name in (
        "ACT ALPHA ANS BLC BLL CHAR-PER-SYLLABLE CMDT DAT DCNN DECLARATIVE-FINST-SPAN "
        "DECLARATIVE-NUM-FINSTS DIGIT-DETECT-DELAY DIGIT-DURATION DIGIT-RECODE-DELAY DO-NOT-HARVEST DO-NOT-QUERY EGS "
        "EPL ER ESC GA IMAGINAL-ACTIVATION IMAGINAL-DELAY IU LE LF LHST MAS MD MODEL-WARNINGS MP MS NCNAR "
        "NEEDS-MOUSE NSJI NU OL OVERSTUFF-AURAL-LOCATION PAS PCT PPM RANDOMIZE-TIME RETRIEVAL-ACTIVATION RHST "
        "RT SACT SEED SHOW-FOCUS CST SIM-HOOK CACHE-SIM-HOOK-RESULTS SOUND-DECAY-TIME STYLE-WARNINGS SUBVOCALIZE-DETECT-DELAY SYLLABLE-RATE "
        "TONE-DETECT-DELAY TONE-RECODE-DELAY TRACE-DETAIL TRACE-FILTER TT UL ULT UNSTUFF-AURAL-LOCATION UT "
        "V VIDT VPFT "
        # the vision module's
        "AUTO-ATTEND DELETE-VISICON-CHUNKS FORCE-VISUAL-COMMANDS OPTIMIZE-VISUAL OVERSTUFF-VISUAL-LOCATION "
        "PIXELS-PER-INCH SCENE-CHANGE-THRESHOLD TRACKING-CLEAR UNSTUFF-VISUAL-LOCATION VIEWING-DISTANCE "
        "VISUAL-ATTENTION-LATENCY VISUAL-FINST-SPAN VISUAL-MOVEMENT-TOLERANCE VISUAL-NUM-FINSTS VISUAL-ONSET-SPAN "
        # the manual module and the device interface
        "CURSOR-FITTS-COEFF CURSOR-NOISE DEFAULT-TARGET-WIDTH INCREMENTAL-MOUSE-MOVES KEY-CLOSURE-TIME MIN-FITTS-TIME "
        "MOTOR-BURST-TIME MOTOR-FEATURE-PREP-TIME MOTOR-INITIATION-TIME PECK-FITTS-COEFF PIXELS-PER-INCH "
        "VIEWING-DISTANCE "
    ).split())

# The hooks a model may set: each takes a string naming a command or one of the model's defuns.
SGP_HOOKS: frozenset[str] = frozenset({":SIM-HOOK"})

# ACT-R 7.27 parameters this project does not provide, each with why: a model that sets one is
# refused rather than run as if the parameter had no effect (docs/actr-features.md).
_INDIRECT = "compiling indirect actions (:cia) and retaining indirect retrievals (:rir) are not implemented"
_HOOK = "hook parameters take Lisp functions, which a model may not pass"
SGP_REFUSED: dict[str, str] = {
    ":CIA": _INDIRECT, ":RIR": _INDIRECT,
    ":USE-TREE": "the decision tree of conflict resolution is not implemented",
    ":DECLARATIVE-STUFFING": "stuffing the retrieval buffer is not implemented",
    **{":" + name: _HOOK for name in (
        "ACTIVATION-OFFSETS ADD-PRODUCTION-HOOK AURAL-ENCODING-HOOK AURAL-LOC-HOOK BL-HOOK CHUNK-ADD-HOOK "
        "CHUNK-MERGE-HOOK CONFLICT-SET-HOOK CYCLE-HOOK DCSC-HOOK NOISE-HOOK PARTIAL-MATCHING-HOOK PPM-HOOK "
        "RETRIEVAL-REQUEST-HOOK RETRIEVAL-SET-HOOK RETRIEVED-CHUNK-HOOK REWARD-HOOK REWARD-NOTIFY-HOOK "
        "SJI-HOOK SPREADING-HOOK UTILITY-HOOK UTILITY-OFFSETS VISUAL-ENCODING-HOOK W-HOOK").split()},
    # the cursor is no visicon feature here, and a window always shows its items in ACT-R's stable order
    ":PROCESS-CURSOR": "the mouse cursor is not a visicon feature here",
    ":STABLE-LOC-NAMES": "a window's items always enter the visicon in ACT-R's stable order",
}

# What this project does not have, where the parameter's default (NIL) turns it off: a model may
# set these only to NIL (traces not printed, partial matching of productions not done).
SGP_NIL_ONLY: dict[str, str] = {
    ":CRT": "the conflict-resolution trace is not printed",
    ":UTRACE": "the utility trace is not printed",
}

# Parameters a model may set only to T (their default): the alternative is not built.
SGP_ONLY_T: dict[str, str] = {
    ":OPTIMIZE-VISUAL": "text is seen as words; sub-letter features are not built (as in ACT-R 7.27, which warns)",
}

SPP_PARAMETERS: frozenset[str] = frozenset({":U", ":REWARD", ":AT", ":FIXED-UTILITY", ":NAME"})
