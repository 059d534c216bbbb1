;; !output! in its forms (a value, a list, a format string, quoted data), !eval!, !bind!,
;; !safe-eval!, !safe-bind! and !stop!; variables used only by !output! (no warning).
(clear-all)
(define-model output-forms
  (sgp :v t)
  (chunk-type thing label count)
  (define-chunks (apple) (next))
  (add-dm (g isa thing label apple count 2))
  (goal-focus g)

  (p show
     =goal> isa thing label =l count =c
     !safe-bind! =d (* =c 10)
     ==>
     !output! =l
     !output! (the =l is =c)
     !output! ("~a times ~s is ~a" =c 10 =d)
     !output! '(=l quoted)
     !output! ("quoted ~s" '(=l =c))
     !safe-eval! (setq *seen* =l)
     !bind! =e (+ =d 1)
     !output! (bound =e)
     =goal> label next)

  (p stop
     =goal> isa thing label next count =c
     !eval! (> =c 1)
     ==>
     !output! ("stopping with ~a" =c)
     !stop!)

  (p never
     =goal> isa thing label next
     ==>
     -goal>)

  (spp stop :u 1))
