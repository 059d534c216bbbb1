;; Vision: print-visicon of features with and without chunk-types, sizes, distances and colors.
(clear-all)
(define-model pv
  (sgp :v nil)
  (add-visicon-features '(isa (visual-location text) screen-x 50 screen-y 20 value (text "b") width 10 height 12)
                        '(isa (visual-location text) screen-x 10 screen-y 30 value (text "a") color red)
                        '(isa (visual-location oval) screen-x 100 screen-y 100 width 20 height 20)
                        '(screen-x 7 screen-y 300 kind dot distance 500)))
