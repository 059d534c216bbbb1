;; Production compilation of the motor style on the manual buffer: a model types "h" and "i"
;; in turn; a key's request is composed with the step after it, a step that queries the manual
;; buffer's state free after a request is not, and the compiled productions fire and learn.
(clear-all)
(define-model compile-manual
  (sgp :esc t :ul t :epl t :pct t :v t :trace-detail high)
  (chunk-type task state key)
  (add-dm (press isa chunk) (next isa chunk) (wait isa chunk) (g isa task state press key "h"))
  (goal-focus g)
  (install-device '("motor" "keyboard"))
  (p press =goal> isa task state press key =k ?manual> state free ==> +manual> cmd press-key key =k =goal> state next)
  (p next-h =goal> isa task state next key "h" ==> =goal> state wait key "i")
  (p next-i =goal> isa task state next key "i" ==> =goal> state wait key "h")
  (p wait =goal> isa task state wait ?manual> state free ==> =goal> state press)
  (spp wait :reward 2))
