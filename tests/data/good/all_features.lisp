;;; Every production feature and model command of the language, in one model.
#| A block comment
   spanning lines. |#
(clear-all)

(define-model All-Features
  (sgp :esc t :lf .05 :rt -1.5 :v nil :trace-detail high)

  (chunk-type counter count step)
  (chunk-type (big-counter (:include counter)) (limit 10) label)
  (chunk-type pair word digit)

  (define-chunks (start) (done))
  (add-dm
   (one isa pair word "one" digit 1)
   (two isa pair word "two" digit 2)
   (goal isa big-counter count 0 step start limit 3 label |MixedCase|))
  (set-base-levels (one 5 -30) (two 1.5))
  (set-all-base-levels 0.5 -10)
  (set-similarities (one two -0.5))
  (goal-focus goal)

  (p count-up "Count while below the limit."
     =goal> isa big-counter count =n - step done < count 3 > limit 0 <= count 2 >= limit 1
     ?retrieval> state free buffer empty
     ?imaginal> state busy
     !eval! (< =n 3)
     !bind! =next (+ =n 1)
     ==>
     =goal> count =next step counting
     +retrieval> isa pair !output! ("looking for" =next) digit =next :recently-retrieved nil
     !output! (counted =n)
     !eval! (setq *total* (+ =next 10))
     !bind! =label (concatenate 'string "n=" (write-to-string =next))
     !output! =label)

  (p found
     =goal> isa big-counter step counting
     =retrieval> isa pair word =w
     ?retrieval> state error buffer full
     ?goal> buffer requested
     ?imaginal> buffer unrequested
     ==>
     +retrieval> =retrieval
     -imaginal>
     @goal> step done label =w
     !output! "found it"
     !stop!)

  (spp count-up :u 10 :reward 2)
  (spp (found) :u 5)

  (p start-again
     =goal> isa big-counter step done
     ==>
     !safe-bind! =zero (- 1 1)
     *goal> step start count =zero))
