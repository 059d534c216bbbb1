"""The Lisp that a model may put in `!eval!`, `!bind!` and `!output!`.

One table serves both sides: the checker rejects any other operator at compile time, and
the runtime's interpreter implements exactly these. Arity is (least, most); most None = any.
"""
from __future__ import annotations

SAFE_FORMS: dict[str, tuple[int, int | None]] = {
    "SETQ": (2, None),
    "DEFVAR": (1, 2),
    "DEFPARAMETER": (2, 2),
    "CONCATENATE": (1, None),
    "STRING-EQUAL": (2, 2),
    "EQUAL": (2, 2),
    "EQ": (2, 2),
    "WRITE-TO-STRING": (1, 1),
    "FORMAT": (2, None),
    "+": (0, None),
    "-": (1, None),
    "*": (0, None),
    "/": (1, None),
    "1+": (1, 1),
    "1-": (1, 1),
    "MOD": (2, 2),
    "MIN": (1, None),
    "MAX": (1, None),
    "ABS": (1, 1),
    "=": (1, None),
    "/=": (1, None),
    "<": (1, None),
    ">": (1, None),
    "<=": (1, None),
    ">=": (1, None),
    "AND": (0, None),
    "OR": (0, None),
    "NOT": (1, 1),
    "NULL": (1, 1),
    "IF": (2, 3),
    "WHEN": (1, None),
    "UNLESS": (1, None),
    "PROGN": (0, None),
    "LIST": (0, None),
    "FIRST": (1, 1),
    "CAR": (1, 1),
    "REST": (1, 1),
    "CDR": (1, 1),
    "LENGTH": (1, 1),
    "RANDOM": (1, 1),
    # ACT-R's own commands that models call from !eval!
    "ACT-R-RANDOM": (1, 1),
    "ACT-R-NOISE": (1, 1),
    "TRIGGER-REWARD": (1, 2),
    # what models write around their productions: definitions, local variables, control
    "DEFUN": (2, None),
    "SETF": (2, None),
    "LET": (1, None),
    "LET*": (1, None),
    "COND": (0, None),
    "CASE": (1, None),
    "DOLIST": (1, None),
    "DOTIMES": (1, None),
    "RETURN": (0, 1),
    "RETURN-FROM": (1, 2),
    "PUSH": (2, 2),
    "POP": (1, 1),
    "INCF": (1, 2),
    "DECF": (1, 2),
    # predicates
    "STRINGP": (1, 1),
    "LISTP": (1, 1),
    "CONSP": (1, 1),
    "ATOM": (1, 1),
    "NUMBERP": (1, 1),
    "INTEGERP": (1, 1),
    "FLOATP": (1, 1),
    "SYMBOLP": (1, 1),
    "ZEROP": (1, 1),
    "PLUSP": (1, 1),
    "MINUSP": (1, 1),
    "EVENP": (1, 1),
    "ODDP": (1, 1),
    "EQL": (2, 2),
    "EQUALP": (2, 2),
    "STRING=": (2, 2),
    "MEMBER": (2, 2),
    # lists
    "CONS": (2, 2),
    "SECOND": (1, 1),
    "THIRD": (1, 1),
    "NTH": (2, 2),
    "NTHCDR": (2, 2),
    "LAST": (1, 1),
    "APPEND": (0, None),
    "REVERSE": (1, 1),
    "MAPCAR": (2, 2),
    "FUNCALL": (1, None),
    "APPLY": (2, 2),
    # strings and numbers
    "STRING-UPCASE": (1, 1),
    "STRING-DOWNCASE": (1, 1),
    "STRING": (1, 1),
    "PRINC-TO-STRING": (1, 1),
    "PRIN1-TO-STRING": (1, 1),
    "SYMBOL-NAME": (1, 1),
    "SUBSEQ": (2, 3),
    "FLOOR": (1, 2),
    "ROUND": (1, 2),
    "TRUNCATE": (1, 2),
    "FLOAT": (1, 1),
    "SQRT": (1, 1),
    "EXPT": (2, 2),
}

# ACT-R commands the model's own modules serve (Model.call): devices and hands, callable from a
# model file's top level and from !eval! as in Lisp ACT-R.
MODEL_COMMANDS: dict[str, tuple[int, int | None]] = {
    "INSTALL-DEVICE": (1, 1),
    "REMOVE-DEVICE": (1, 1),
    "CURRENT-DEVICES": (1, 1),
    "START-HAND-AT-MOUSE": (0, 0),
    "START-HANDS-AT-HOME": (0, 0),
    "START-HAND-AT-KEY": (2, 2),
    "START-HAND-AT-KEYPAD": (0, 0),
    "SET-HAND-LOCATION": (3, 4),
    "SET-HAND-LOCATION-FCT": (2, 3),
    "SET-CURSOR-POSITION": (2, 4),
    # the vision module's, which change what the model sees
    "ADD-VISICON-FEATURES": (0, None),
    "MODIFY-VISICON-FEATURES": (0, None),
    "DELETE-VISICON-FEATURES": (0, None),
    "DELETE-ALL-VISICON-FEATURES": (0, 0),
    "PRINT-VISICON": (0, 0),
    # the experiment windows' (the AGI)
    "OPEN-EXP-WINDOW": (1, None),
    "CLOSE-EXP-WINDOW": (0, 1),
    "CLOSE-ALL-EXP-WINDOWS": (0, 0),
    "SELECT-EXP-WINDOW": (0, 1),
    "CLEAR-EXP-WINDOW": (0, 1),
    "CREATE-TEXT-FOR-EXP-WINDOW": (2, None),
    "ADD-TEXT-TO-EXP-WINDOW": (2, None),
    "CREATE-BUTTON-FOR-EXP-WINDOW": (1, None),
    "ADD-BUTTON-TO-EXP-WINDOW": (1, None),
    "CREATE-LINE-FOR-EXP-WINDOW": (3, 4),
    "ADD-LINE-TO-EXP-WINDOW": (3, 4),
    "MODIFY-LINE-FOR-EXP-WINDOW": (3, 4),
    "ADD-ITEMS-TO-EXP-WINDOW": (1, None),
    "REMOVE-ITEMS-FROM-EXP-WINDOW": (1, None),
    "VISIBLE-VIRTUALS-AVAILABLE?": (0, 0),
    # the dispatcher's: a command (a client's, or the model's own) called by its name
    "CALL-ACT-R-COMMAND": (1, None),
}
SAFE_FORMS.update(MODEL_COMMANDS)

# Forms whose first argument names a global that is assigned rather than evaluated.
GLOBAL_DEFINERS = ("SETQ", "DEFVAR", "DEFPARAMETER")

# Forms a model file may hold at top level, around its define-model, besides calls of its
# own defuns: ACT-R's reload evaluates them in file order.
TOPLEVEL_FORMS = frozenset(SAFE_FORMS) - {"RETURN", "RETURN-FROM"}

# Lisp that reaches outside the model — files, processes, the reader, the evaluator. Named so
# that the diagnostic says why it is refused rather than that it is merely unknown.
UNSAFE_FORMS = frozenset({
    "OPEN", "LOAD", "EVAL", "COMPILE", "COMPILE-FILE", "RUN-PROGRAM", "SB-EXT:RUN-PROGRAM",
    "UIOP:RUN-PROGRAM", "RUN-SHELL-COMMAND", "WITH-OPEN-FILE", "WITH-OPEN-STREAM", "DELETE-FILE",
    "RENAME-FILE", "PROBE-FILE", "DIRECTORY", "ENSURE-DIRECTORIES-EXIST", "READ", "READ-LINE",
    "READ-CHAR", "READ-FROM-STRING", "READ-DELIMITED-LIST", "SYMBOL-FUNCTION", "SYMBOL-VALUE",
    "FDEFINITION", "SET", "INTERN", "FIND-SYMBOL", "MAKUNBOUND", "FMAKUNBOUND", "QUIT", "EXIT",
    "SB-EXT:QUIT", "SB-EXT:EXIT", "REQUIRE", "QL:QUICKLOAD", "DEFMACRO", "MACROLET",
    "SET-MACRO-CHARACTER", "SET-DISPATCH-MACRO-CHARACTER", "DRIBBLE", "ED", "SHELL",
})


def is_global_name(name: str) -> bool:
    """Globals follow the Lisp earmuff convention `*name*`; nothing else may be assigned."""
    return len(name) > 2 and name.startswith("*") and name.endswith("*")
