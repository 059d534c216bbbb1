"""What every model has without declaring it: ACT-R 7's buffers, their queries, the chunk-types
the modules use, and the names of the parameters `sgp` and `spp` accept."""
from __future__ import annotations

# buffer → the queries (?buffer> NAME value) it answers, with their legal values (None = any).
_STATE = ("FREE", "BUSY", "ERROR")
_BUFFER = ("EMPTY", "FULL", "REQUESTED", "UNREQUESTED", "FAILURE")
_COMMON = {"STATE": _STATE, "BUFFER": _BUFFER, "ERROR": (True, None)}
BUFFERS: dict[str, dict[str, tuple | None]] = {
    "GOAL": dict(_COMMON),
    "RETRIEVAL": {**_COMMON, "RECENTLY-RETRIEVED": (True, None)},
    "IMAGINAL": dict(_COMMON),
    "AURAL-LOCATION": {**_COMMON, "ATTENDED": (True, None)},
    "AURAL": dict(_COMMON),
    "VOCAL": {**_COMMON, "PREPARATION": _STATE, "PROCESSOR": _STATE, "EXECUTION": _STATE,
              "LAST-COMMAND": None},
    "MOTOR": {**_COMMON, "ARM": None},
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
}

# Slots a request to each buffer takes when it names no chunk-type (ACT-R 7 style).
REQUEST_SLOTS: dict[str, tuple[str, ...]] = {
    "AURAL": ("EVENT", "CMD"),
    "AURAL-LOCATION": CHUNK_TYPES["AUDIO-EVENT"] + (":ATTENDED",),
    "VOCAL": ("CMD", "STRING"),
    "MOTOR": CHUNK_TYPES["MOTOR-ACTION"],
}

# The buffers of modules whose times ACT-R varies with :randomize-time and this project does not.
UNRANDOMIZED_BUFFERS: frozenset[str] = frozenset({"MOTOR"})

# The buffers production compilation composes (ACT-R's goal, imaginal, retrieval, perceptual
# and motor styles).
COMPILED_BUFFERS: frozenset[str] = frozenset({"GOAL", "IMAGINAL", "RETRIEVAL", "AURAL", "AURAL-LOCATION", "VOCAL"})

# The buffers whose modules take modification requests (*buffer>), as in ACT-R 7.27.
MOD_REQUEST_BUFFERS: tuple[str, ...] = ("GOAL", "IMAGINAL")

# Request parameters (slot names that start with a colon).
REQUEST_PARAMETERS: dict[str, tuple[str, ...]] = {
    "RETRIEVAL": (":RECENTLY-RETRIEVED", ":MP-VALUE", ":RT-VALUE"),
    "AURAL-LOCATION": (":ATTENDED",),
}

SGP_PARAMETERS: frozenset[str] = frozenset(
    ":" + name for name in (
        "ALPHA ANS BLC BLL CHAR-PER-SYLLABLE CMDT DAT DCNN DECLARATIVE-FINST-SPAN "
        "DECLARATIVE-NUM-FINSTS DIGIT-DETECT-DELAY DIGIT-DURATION DIGIT-RECODE-DELAY DO-NOT-HARVEST DO-NOT-QUERY EGS "
        "EPL ER ESC GA IMAGINAL-ACTIVATION IMAGINAL-DELAY IU LE LF LHST MAS MD MODEL-WARNINGS MP MS NCNAR "
        "NEEDS-MOUSE NSJI NU OL OVERSTUFF-AURAL-LOCATION PAS PCT RANDOMIZE-TIME RETRIEVAL-ACTIVATION RHST "
        "RT SACT SEED SHOW-FOCUS SOUND-DECAY-TIME STYLE-WARNINGS SUBVOCALIZE-DETECT-DELAY SYLLABLE-RATE "
        "TONE-DETECT-DELAY TONE-RECODE-DELAY TRACE-DETAIL TRACE-FILTER TT UL UNSTUFF-AURAL-LOCATION UT "
        "V VIDT VPFT "
    ).split())

# ACT-R 7.27 parameters this project does not provide, each with why: a model that sets one is
# refused rather than run as if the parameter had no effect (docs/actr-features.md).
_INDIRECT = "compiling indirect actions (:cia) and retaining indirect retrievals (:rir) are not implemented"
_HOOK = "hook parameters take Lisp functions, which a model may not pass"
_NO_MODULE = "this project has no vision or manual-motor module"
SGP_REFUSED: dict[str, str] = {
    ":CIA": _INDIRECT, ":RIR": _INDIRECT,
    ":PPM": "partial matching of productions is not implemented",
    ":USE-TREE": "the decision tree of conflict resolution is not implemented",
    ":DECLARATIVE-STUFFING": "stuffing the retrieval buffer is not implemented",
    **{":" + name: _HOOK for name in (
        "ACTIVATION-OFFSETS ADD-PRODUCTION-HOOK AURAL-ENCODING-HOOK AURAL-LOC-HOOK BL-HOOK CHUNK-ADD-HOOK "
        "CHUNK-MERGE-HOOK CONFLICT-SET-HOOK CYCLE-HOOK DCSC-HOOK NOISE-HOOK PARTIAL-MATCHING-HOOK PPM-HOOK "
        "RETRIEVAL-REQUEST-HOOK RETRIEVAL-SET-HOOK RETRIEVED-CHUNK-HOOK REWARD-HOOK REWARD-NOTIFY-HOOK SIM-HOOK "
        "SJI-HOOK SPREADING-HOOK UTILITY-HOOK UTILITY-OFFSETS VISUAL-ENCODING-HOOK W-HOOK").split()},
    **{":" + name: _NO_MODULE for name in (
        "AUTO-ATTEND CURSOR-FITTS-COEFF CURSOR-NOISE DEFAULT-TARGET-WIDTH DELETE-VISICON-CHUNKS "
        "FORCE-VISUAL-COMMANDS INCREMENTAL-MOUSE-MOVES KEY-CLOSURE-TIME MIN-FITTS-TIME MOTOR-BURST-TIME "
        "MOTOR-FEATURE-PREP-TIME MOTOR-INITIATION-TIME OPTIMIZE-VISUAL OVERSTUFF-VISUAL-LOCATION PECK-FITTS-COEFF "
        "PIXELS-PER-INCH PROCESS-CURSOR SCENE-CHANGE-THRESHOLD STABLE-LOC-NAMES TRACKING-CLEAR "
        "UNSTUFF-VISUAL-LOCATION VIEWING-DISTANCE VISUAL-ATTENTION-LATENCY VISUAL-FINST-SPAN "
        "VISUAL-MOVEMENT-TOLERANCE VISUAL-NUM-FINSTS VISUAL-ONSET-SPAN").split()},
}

# Traces this project does not print: a model may set them only to NIL (off, their default).
SGP_TRACES_OFF: dict[str, str] = {
    ":ACT": "the activation trace", ":CRT": "the conflict-resolution trace", ":CST": "the conflict-set trace",
    ":ULT": "the utility-learning trace", ":UTRACE": "the utility trace",
}

SPP_PARAMETERS: frozenset[str] = frozenset({":U", ":REWARD", ":AT", ":FIXED-UTILITY", ":NAME"})
