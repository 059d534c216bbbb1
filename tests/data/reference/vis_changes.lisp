;; Vision: features that cannot be made (warned, their names used up as Lisp uses them), then
;; changes from outside the model (tests/engine/test_vision.py makes them, and the README says
;; which Lisp calls printed vis_changes.visicon and vis_changes2.visicon).
(clear-all)
(define-model vis-changes
  (sgp :v t)
  (add-visicon-features '(screen-x 10) '(screen-x 10 screen-y "a")
                        '(isa (visual-location text) screen-x 1 screen-y 2 value (text "ok"))))
