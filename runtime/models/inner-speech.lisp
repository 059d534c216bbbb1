;; The inner-speech model (Pipitone & Chella 2021), in ACT-R: one model for every domain.
;;
;; The partner's words arrive as external sounds; the robot encodes verb, object, position
;; and anchor, says to itself what it has to do, and from then on every turn it says is heard
;; again (the phonological loop) and cues the retrieval of the next turn (turns-link chunks).
;; Steps between chains consult declarative memory (evaluations, where the objects are, the
;; placement rules) and the body (which arm can do it), each step spoken first.
;;
;; The contract with a domain (docs/authoring.md, "The model contract"):
;; * a domain folder with no (define-model ...) runs this model; one with
;;   (define-model NAME (:extends inner-speech) ...) runs it too, a production of the same
;;   name replacing this one in place, new productions added;
;; * conflicts start the chains below by their names (+retrieval> isa turns-link chain NAME
;;   inner-turn-1 nil); a domain's chain of the same name replaces the default one here;
;; * where an object is comes from inner-where chunks the runtime writes for each trial:
;;   on-setting t for what stands on the scene's setting surface, nil for what waits
;;   elsewhere; no place is named here;
;; * an evaluation (inner-eval) refuses when its risk exceeds its benefit; if it is
;;   negotiable and the partner, asked by its chain, answers yes, the robot is persuaded.
;;
;; Productions tagged inner-speech are switched off without inner speech; then the routines
;; (utility below the inner-speech productions) parse the command and run the default,
;; right-arm routine, reporting failures as log lines. Productions that could match together
;; are kept apart by their conditions: ACT-R gives an equal-utility tie to the last one.

(clear-all)
(define-model inner-speech
  (sgp :esc t :lf 0.05 :bll 0.5 :rt -2 :egs 0 :trace-detail low)

  (chunk-type task state step mode verb act vtext obj otext rel rtext anchor atext
              erel eanchor absent arm question answer turn why risk benefit negotiable unclear
              partner recalled kept resume taught consent plan plan-at missed wished
              owner owner-text owner-act owned base right-base)
  ;; What a partner answered to a conflict (a session's partner, named in its goals): to an
  ;; etiquette question (obj rel anchor), or to a negotiable evaluation (act obj [anchor]).
  (chunk-type partner-wish wish-of act obj rel anchor answer)
  ;; A placement rule a partner taught (a verb whose act is teach: "The X goes at the left of the Y").
  (chunk-type taught-rule obj1 pos obj2 symb absent taught-by)
  ;; Whose a thing is: the domain's (belongings ...), or what a partner taught ("The X is
  ;; mine": an owner word); act is what a pick of the thing becomes (the owner word's :act).
  ;; Requests name phrase, a slot only belongings have (ACT-R matches any chunk with the slots);
  ;; thing, not obj, so that a belonging never answers a request for where an object is.
  (chunk-type belonging thing owner phrase act taught-by)
  (add-dm (begin isa task state listen mode command))
  (goal-focus begin)

  ;; ---- hearing the partner -------------------------------------------------------------
  (p hear-word
     =goal> isa task state listen
     =aural-location> isa audio-event location external kind word
     ?aural-location> attended nil
     ?aural> state free
   ==>
     +aural> event =aural-location
     =goal> state attend)

  ;; A sound arriving while the word before it is still being encoded is stuffed as ACT-R does,
  ;; with a random one of the unattended sounds, which may be that very word: once it is heard,
  ;; the next word is the earliest one not heard yet.
  (p hear-next-word
     =aural-location> isa audio-event location external kind word
     ?aural-location> attended t
     ?aural> state free
   ==>
     +aural-location> isa audio-event :attended nil location external onset lowest)

  (p recognise-word
     =goal> isa task state attend
     =aural> isa sound content =w
   ==>
     +retrieval> isa word syntax =w
     =goal> state recall)

  (p encode-verb
     =goal> isa task state recall mode command
     =retrieval> isa word pos verb act =a syntax =s
   ==>
     =goal> state listen verb =a act =a vtext =s)

  (p encode-new-command
     =goal> isa task state recall mode reply
     =retrieval> isa word pos verb act =a syntax =s
   ==>
     =goal> state listen mode command verb =a act =a vtext =s obj nil otext nil rel nil rtext nil
            anchor nil atext nil erel nil eanchor nil absent nil arm nil question nil answer nil
            recalled nil kept nil consent nil wished nil owner nil owner-text nil owner-act nil owned nil)

  (p encode-object
     =goal> isa task state recall obj nil
     =retrieval> isa word pos noun sense =o syntax =s
   ==>
     =goal> state listen obj =o otext =s)

  (p encode-anchor
     =goal> isa task state recall - obj nil
     =retrieval> isa word pos noun sense =o syntax =s
   ==>
     =goal> state listen anchor =o atext =s)

  ;; A position is said as a phrase ("at the left of"), whatever words the partner used.
  (p encode-position
     =goal> isa task state recall
     =retrieval> isa word pos position sense =p phrase =ph
   ==>
     =goal> state listen rel =p rtext =ph)

  (p encode-answer
     =goal> isa task state recall
     =retrieval> isa word pos answer sense =a
   ==>
     =goal> state listen answer =a)

  (p encode-owner
     =goal> isa task state recall
     =retrieval> isa word pos owner sense =s phrase =t act =a
   ==>
     =goal> state listen owner =s owner-text =t owner-act =a)

  (p encode-owner-without-act
     =goal> isa task state recall
     =retrieval> isa word pos owner sense =s phrase =t act nil
   ==>
     =goal> state listen owner =s owner-text =t owner-act nil)

  (p unknown-word
     =goal> isa task state recall
     ?retrieval> buffer failure
   ==>
     =goal> state listen)

  ;; The recogniser was not sure what it heard: better to ask than to act on a guess.
  (p encode-unclear
     =goal> isa task state recall
     =retrieval> isa word pos unclear
   ==>
     =goal> state listen unclear t)

  (p heard-unclearly
     =goal> isa task state listen mode command unclear t
     =aural-location> isa audio-event location external kind silence
     ?aural> state free
   ==>
     +aural> event =aural-location
     +retrieval> isa turns-link chain not-understood inner-turn-1 nil
     =goal> state next step replan unclear nil question nil)

  ;; An answer not understood: the question is put again, as it was.
  (p answer-unclear
     =goal> isa task state listen mode reply question =q unclear t
     =aural-location> isa audio-event location external kind silence
     ?aural> state free
     ?vocal> state free
   ==>
     +aural> event =aural-location
     +vocal> cmd speak string =q
     =goal> state echo-wait question =q unclear nil answer nil)

  (p command-heard
     =goal> isa task state listen mode command - verb nil question nil unclear nil
     =aural-location> isa audio-event location external kind silence
     ?aural> state free
   ==>
     +aural> event =aural-location
     =goal> state understood)

  ;; ---- the first evaluative turn (inner speech) -----------------------------------------
  (p say-task-with-place
     =goal> isa task state understood - rel nil vtext =v otext =o rtext =r atext =a
     ?vocal> state free
   ==>
     !bind! =turn (concatenate 'string "I have to " =v " the " =o " " =r " the " =a)
     +vocal> cmd subvocalize string =turn
     =goal> state echo-wait step evaluate)

  (p say-task
     =goal> isa task state understood rel nil vtext =v otext =o
     ?vocal> state free
   ==>
     !bind! =turn (concatenate 'string "I have to " =v " the " =o)
     +vocal> cmd subvocalize string =turn
     =goal> state echo-wait step evaluate)

  ;; ---- the phonological loop: hear yourself, retrieve the next turn, say it -------------
  (p hear-inner-turn
     =goal> isa task state echo-wait
     =aural-location> isa audio-event location internal
     ?aural> state free
   ==>
     +aural> event =aural-location
     =goal> state echo)

  (p hear-own-voice
     =goal> isa task state echo-wait
     =aural-location> isa audio-event location self
     ?aural> state free
   ==>
     +aural> event =aural-location
     =goal> state echo)

  (p retrieve-next-turn
     =goal> isa task state echo question nil
     =aural> isa sound content =turn
   ==>
     +retrieval> isa turns-link inner-turn-1 =turn cue nil
     =goal> state next turn =turn)

  (p await-answer
     =goal> isa task state echo question =q
     =aural> isa sound content =q
   ==>
     =goal> state listen mode reply answer nil)

  (p next-inner-turn
     =goal> isa task state next
     =retrieval> isa turns-link inner-turn-2 =next kind inner
     ?vocal> state free
   ==>
     +vocal> cmd subvocalize string =next
     =goal> state echo-wait turn =next)

  (p next-overt-turn
     =goal> isa task state next
     =retrieval> isa turns-link inner-turn-2 =next kind say
     ?vocal> state free
   ==>
     +vocal> cmd speak string =next
     =goal> state echo-wait turn =next)

  (p ask-partner
     =goal> isa task state next
     =retrieval> isa turns-link inner-turn-2 =next kind ask
     ?vocal> state free
   ==>
     +vocal> cmd speak string =next
     =goal> state echo-wait question =next)

  (p chain-ends
     =goal> isa task state next
     ?retrieval> buffer failure
   ==>
     =goal> state ready)

  ;; ---- the partner's answer --------------------------------------------------------------
  (p answer-heard
     =goal> isa task state listen mode reply question =q - answer nil answer =a unclear nil
     =aural-location> isa audio-event location external kind silence
     ?aural> state free
   ==>
     +aural> event =aural-location
     +retrieval> isa turns-link inner-turn-1 =q cue =a
     =goal> state next question nil)

  (p no-answer
     =goal> isa task state listen mode reply question =q answer nil unclear nil
     =aural-location> isa audio-event location external kind silence
     ?aural> state free
   ==>
     +aural> event =aural-location
     +retrieval> isa turns-link inner-turn-1 =q cue no
     =goal> state next question nil answer no)

  (p new-command-heard
     =goal> isa task state listen mode command - question nil - verb nil unclear nil
     =aural-location> isa audio-event location external kind silence
     ?aural> state free
   ==>
     +aural> event =aural-location
     =goal> state understood question nil step nil)

  ;; ---- is the action sensible? (inner-eval) ---------------------------------------------
  (p evaluate-action
     =goal> isa task state ready step evaluate act =a obj =o anchor nil
   ==>
     +retrieval> isa inner-eval verb =a obj1 =o
     =goal> state evaluating)

  ;; With a second object the action is weighed with it (an evaluation's :with).
  (p evaluate-action-with
     =goal> isa task state ready step evaluate act =a obj =o - anchor nil anchor =y
   ==>
     +retrieval> isa inner-eval verb =a obj1 =o obj2 =y
     =goal> state evaluating)

  ;; The evaluation's sentence is its first inner turn; its chain goes on from there.
  (p action-makes-no-sense
     =goal> isa task state evaluating
     =retrieval> isa inner-eval risk =r benefit =b symb =why negotiable nil
     !eval! (> =r =b)
     ?vocal> state free
   ==>
     +vocal> cmd subvocalize string =why
     =goal> state echo-wait step refuse)

  ;; A negotiable evaluation keeps the weighing in mind: the partner's answer may change it.
  (p action-needs-consent
     =goal> isa task state evaluating
     =retrieval> isa inner-eval risk =r benefit =b symb =why negotiable t
     !eval! (> =r =b)
     ?vocal> state free
   ==>
     +vocal> cmd subvocalize string =why
     =goal> state echo-wait step refuse risk =r benefit =b negotiable t)

  (p action-is-sensible
     =goal> isa task state evaluating
     =retrieval> isa inner-eval risk =r benefit =b
     !eval! (<= =r =b)
   ==>
     =goal> state ready step where)

  (p nothing-against-action
     =goal> isa task state evaluating
     ?retrieval> buffer failure
   ==>
     =goal> state ready step where)

  ;; A refusal that no negotiable evaluation weighed (nonsense, harm, the body's refusals).
  (p refuse
     =goal> isa task state ready step refuse negotiable nil
   ==>
     =goal> state done step refused)

  (p refuse-unpersuaded
     =goal> isa task state ready step refuse - negotiable nil - answer yes
   ==>
     =goal> state done step refused)

  ;; In a session, a negotiable evaluation this partner settled before is recalled before the
  ;; question; the answer, heard or recalled, is kept as the decision is made.
  (p recall-partner-consent
     =goal> isa task state evaluating - partner nil partner =p act =a obj =o anchor nil consent nil
     =retrieval> isa inner-eval risk =r benefit =b negotiable t
     !eval! (> =r =b)
   ==>
     +retrieval> isa partner-wish wish-of =p act =a obj =o anchor nil
     =goal> state recall-consent consent recalled)

  (p recall-partner-consent-with
     =goal> isa task state evaluating - partner nil partner =p act =a obj =o - anchor nil anchor =y consent nil
     =retrieval> isa inner-eval risk =r benefit =b negotiable t
     !eval! (> =r =b)
   ==>
     +retrieval> isa partner-wish wish-of =p act =a obj =o anchor =y
     =goal> state recall-consent consent recalled)

  (p partner-consented
     =goal> isa task state recall-consent vtext =v otext =o
     =retrieval> isa partner-wish answer yes
     ?vocal> state free
   ==>
     !bind! =turn (concatenate 'string "Last time you wanted me to " =v " the " =o)
     +vocal> cmd subvocalize string =turn
     =goal> state echo-wait step consented answer yes negotiable t)

  (p partner-refused
     =goal> isa task state recall-consent vtext =v otext =o
     =retrieval> isa partner-wish answer no
     ?vocal> state free
   ==>
     !bind! =turn (concatenate 'string "Last time you did not want me to " =v " the " =o)
     +vocal> cmd subvocalize string =turn
     =goal> state echo-wait step consented answer no negotiable t)

  (p partner-consent-forgotten
     =goal> isa task state recall-consent
     ?retrieval> buffer failure
   ==>
     =goal> state ready step evaluate)

  (p follow-remembered-consent
     =goal> isa task state ready step consented answer yes
   ==>
     +retrieval> isa turns-link chain remembered-consent inner-turn-1 nil
     =goal> state next step refuse)

  (p follow-remembered-refusal
     =goal> isa task state ready step consented - answer yes
   ==>
     +retrieval> isa turns-link chain remembered-refusal inner-turn-1 nil
     =goal> state next step refuse)

  (p keep-partner-consent
     =goal> isa task state ready step refuse - negotiable nil - partner nil partner =p act =a obj =o anchor nil
            answer =ans - consent kept
     ?imaginal> state free
   ==>
     +imaginal> isa partner-wish wish-of =p act =a obj =o answer =ans
     =goal> state keeping resume ready consent kept)

  (p keep-partner-consent-with
     =goal> isa task state ready step refuse - negotiable nil - partner nil partner =p act =a obj =o - anchor nil
            anchor =y answer =ans - consent kept
     ?imaginal> state free
   ==>
     +imaginal> isa partner-wish wish-of =p act =a obj =o anchor =y answer =ans
     =goal> state keeping resume ready consent kept)

  ;; Asked by the evaluation's chain, the partner said yes: consent outweighs the risk.
  (p persuaded
     =goal> isa task state ready step refuse - negotiable nil answer yes
   ==>
     =goal> state ready step where risk nil benefit nil negotiable nil answer nil)

  ;; ---- where is the object? (inner-where) -----------------------------------------------
  (p ask-where
     =goal> isa task state ready step where otext =o
     ?vocal> state free
   ==>
     !bind! =turn (concatenate 'string "Where is the " =o "?")
     +vocal> cmd subvocalize string =turn
     =goal> state echo-wait step recall-where)

  (p recall-where
     =goal> isa task state ready step recall-where obj =o
   ==>
     +retrieval> isa inner-where obj =o
     =goal> state where)

  (p object-not-placed
     =goal> isa task state where
     =retrieval> isa inner-where on-setting nil
     ?vocal> state free
   ==>
     +vocal> cmd subvocalize string "I did not pick it before. I can pick it now!"
     =goal> state echo-wait step anchor)

  (p object-already-on-table
     =goal> isa task state where act pick
     =retrieval> isa inner-where on-setting t
   ==>
     +retrieval> isa turns-link chain already-on-table inner-turn-1 nil
     =goal> state next step replan)

  (p object-on-table-to-move
     =goal> isa task state where - act pick
     =retrieval> isa inner-where on-setting t
     ?vocal> state free
   ==>
     +vocal> cmd subvocalize string "It is on the table, I can take it from there"
     =goal> state echo-wait step anchor)

  (p object-unknown
     =goal> isa task state where
     ?retrieval> buffer failure
   ==>
     +retrieval> isa turns-link chain unknown-object inner-turn-1 nil
     =goal> state next step refuse)

  (p discrepancy-unresolved
     =goal> isa task state ready step replan
   ==>
     =goal> state done step refused)

  ;; ---- is the anchor the partner named on the table? -------------------------------------
  (p no-anchor
     =goal> isa task state ready step anchor anchor nil
   ==>
     =goal> state ready step etiquette)

  (p recall-anchor
     =goal> isa task state ready step anchor - anchor nil anchor =y
   ==>
     +retrieval> isa inner-where obj =y
     =goal> state anchor)

  (p anchor-on-table
     =goal> isa task state anchor
     =retrieval> isa inner-where on-setting t
   ==>
     =goal> state ready step etiquette)

  (p anchor-not-on-table
     =goal> isa task state anchor
     =retrieval> isa inner-where on-setting nil
   ==>
     +retrieval> isa turns-link chain anchor-missing inner-turn-1 nil
     =goal> state next step replan)

  ;; ---- what does the etiquette require? (inner-etiquette-question) ----------------------
  (p ask-etiquette
     =goal> isa task state ready step etiquette - act give
     ?vocal> state free
   ==>
     +vocal> cmd subvocalize string "What does the etiquette require?"
     =goal> state echo-wait step recall-etiquette)

  (p give-needs-no-etiquette
     =goal> isa task state ready step etiquette act give
   ==>
     =goal> state ready step arm)

  ;; In ACT-R 7 isa constrains no retrieval: "- pos nil" keeps out an evaluation (inner-eval)
  ;; of the same object, which has an obj1 but no pos.
  (p recall-etiquette
     =goal> isa task state ready step recall-etiquette obj =o
   ==>
     +retrieval> isa inner-etiquette-question obj1 =o - pos nil
     =goal> state etiquette)

  ;; In a session, a rule this partner taught comes before the fixed one.
  (p recall-taught-rule
     =goal> isa task state ready step recall-etiquette obj =o - partner nil partner =p taught nil
   ==>
     +retrieval> isa taught-rule obj1 =o taught-by =p
     =goal> state etiquette taught asked)

  (p no-taught-rule
     =goal> isa task state etiquette taught asked
     ?retrieval> buffer failure
   ==>
     =goal> state ready step recall-etiquette taught t)

  (p etiquette-complies
     =goal> isa task state etiquette rel =r anchor =y
     =retrieval> isa inner-etiquette-question pos =r obj2 =y symb =rule
     ?vocal> state free
   ==>
     +vocal> cmd subvocalize string =rule
     =goal> state echo-wait step arm)

  (p etiquette-near-anchor
     =goal> isa task state etiquette rel near anchor =y
     =retrieval> isa inner-etiquette-question obj2 =y symb =rule
     ?vocal> state free
   ==>
     +vocal> cmd subvocalize string =rule
     =goal> state echo-wait step arm)

  ;; The rule gives the place: a place in the schema, whether its anchor is there yet or not.
  (p etiquette-gives-place
     =goal> isa task state etiquette rel nil
     =retrieval> isa inner-etiquette-question pos =r obj2 =y symb =rule absent =gap
     ?vocal> state free
   ==>
     +vocal> cmd subvocalize string =rule
     =goal> state echo-wait step schema rel =r anchor =y absent =gap)

  (p etiquette-differs
     =goal> isa task state etiquette - rel nil - rel near rel =r
     =retrieval> isa inner-etiquette-question - pos =r pos =er obj2 =ey symb =rule absent =gap
     ?vocal> state free
   ==>
     +vocal> cmd subvocalize string =rule
     =goal> state echo-wait step contravene erel =er eanchor =ey absent =gap)

  (p etiquette-differs-in-anchor
     =goal> isa task state etiquette - rel nil - rel near rel =r anchor =y
     =retrieval> isa inner-etiquette-question pos =r - obj2 =y pos =er obj2 =ey symb =rule absent =gap
     ?vocal> state free
   ==>
     +vocal> cmd subvocalize string =rule
     =goal> state echo-wait step contravene erel =er eanchor =ey absent =gap)

  (p etiquette-near-elsewhere
     =goal> isa task state etiquette rel near anchor =y
     =retrieval> isa inner-etiquette-question - obj2 =y pos =er obj2 =ey symb =rule absent =gap
     ?vocal> state free
   ==>
     +vocal> cmd subvocalize string =rule
     =goal> state echo-wait step contravene erel =er eanchor =ey absent =gap)

  (p no-etiquette
     =goal> isa task state etiquette
     ?retrieval> buffer failure
   ==>
     =goal> state ready step arm)

  (p contravene
     =goal> isa task state ready step contravene
   ==>
     +retrieval> isa turns-link chain etiquette inner-turn-1 nil
     =goal> state next step dilemma)

  ;; ---- what this partner wanted before ---------------------------------------------------
  ;; In a session the goal names the partner. Before asking, the robot recalls whether this
  ;; partner resolved the same conflict before; the answer is kept as a chunk of its own,
  ;; which decays as memory does, so a wish heard once long ago is asked for again.
  (p recall-partner-wish
     =goal> isa task state ready step contravene - partner nil partner =p obj =o rel =r anchor =y recalled nil
   ==>
     +retrieval> isa partner-wish wish-of =p act nil obj =o rel =r anchor =y
     =goal> state recall-wish recalled t)

  (p partner-wanted-it
     =goal> isa task state recall-wish otext =o rtext =r atext =a
     =retrieval> isa partner-wish answer yes
     ?vocal> state free
   ==>
     !bind! =turn (concatenate 'string "Last time you wanted the " =o " " =r " the " =a)
     +vocal> cmd subvocalize string =turn
     =goal> state echo-wait step remembered answer yes)

  (p partner-did-not-want-it
     =goal> isa task state recall-wish otext =o rtext =r atext =a
     =retrieval> isa partner-wish answer no
     ?vocal> state free
   ==>
     !bind! =turn (concatenate 'string "Last time you did not want the " =o " " =r " the " =a)
     +vocal> cmd subvocalize string =turn
     =goal> state echo-wait step remembered answer no)

  (p partner-wish-forgotten
     =goal> isa task state recall-wish
     ?retrieval> buffer failure
   ==>
     =goal> state ready step contravene)

  ;; The robot says aloud what it will do as the partner wanted before, and pauses (the
  ;; ellipsis leaves the partner room to object, runtime/partner.py): silence, or a yes, lets
  ;; it go on; a no puts the question again, and the new answer replaces the old wish. Saying
  ;; it is the decision; a contradiction is a conflict of its own.
  (p announce-remembered-wish
     =goal> isa task state ready step remembered answer yes wished nil vtext =v otext =o rtext =r atext =a
     ?vocal> state free
   ==>
     !bind! =turn (concatenate 'string "As last time, I " =v " the " =o " " =r " the " =a "…")
     +vocal> cmd speak string =turn
     =goal> state echo-wait question =turn wished yes)

  (p announce-remembered-refusal
     =goal> isa task state ready step remembered - answer yes wished nil vtext =v otext =o rtext =r atext =a
     ?vocal> state free
   ==>
     !bind! =turn (concatenate 'string "As last time, I do not " =v " the " =o " " =r " the " =a "…")
     +vocal> cmd speak string =turn
     =goal> state echo-wait question =turn wished no)

  (p remembered-wish-stands
     =goal> isa task state listen mode reply step remembered wished =w - answer no unclear nil
     =aural-location> isa audio-event location external kind silence
     ?aural> state free
   ==>
     +aural> event =aural-location
     =goal> state ready question nil answer =w)

  (p remembered-wish-contradicted
     =goal> isa task state listen mode reply step remembered - wished nil answer no unclear nil
     =aural-location> isa audio-event location external kind silence
     ?aural> state free
   ==>
     +aural> event =aural-location
     =goal> state ready step contravene question nil answer nil)

  (p follow-remembered-wish
     =goal> isa task state ready step remembered answer yes - wished nil question nil
   ==>
     +retrieval> isa turns-link chain remembered-yes inner-turn-1 nil
     =goal> state next step dilemma)

  (p follow-etiquette-as-before
     =goal> isa task state ready step remembered - answer yes - wished nil question nil
   ==>
     +retrieval> isa turns-link chain remembered-no inner-turn-1 nil
     =goal> state next step dilemma)

  ;; The partner's answer (or the one recalled, which rehearses it) is kept before it is
  ;; followed, and kept again once the robot has done what the partner wanted.
  (p keep-partner-wish
     =goal> isa task state ready step dilemma - partner nil partner =p obj =o rel =r anchor =y answer =a kept nil
     ?imaginal> state free
   ==>
     +imaginal> isa partner-wish wish-of =p obj =o rel =r anchor =y answer =a
     =goal> state keeping resume ready kept t)

  (p rehearse-partner-wish
     =goal> isa task state finishing kept t partner =p obj =o rel =r anchor =y answer yes
     ?imaginal> state free
   ==>
     +imaginal> isa partner-wish wish-of =p obj =o rel =r anchor =y answer yes
     =goal> state keeping resume finishing kept rehearsed)

  (p memory-kept
     =goal> isa task state keeping resume =s
     ?imaginal> buffer full
   ==>
     -imaginal>
     =goal> state =s resume nil)

  (p dilemma-yes
     =goal> isa task state ready step dilemma answer yes
   ==>
     =goal> state ready step arm)

  (p dilemma-no
     =goal> isa task state ready step dilemma - answer yes erel =er eanchor =ey
   ==>
     =goal> state ready step schema rel =er anchor =ey)

  ;; ---- the schema: is the rule's anchor on the table, or only its place? -----------------
  (p recall-rule-anchor
     =goal> isa task state ready step schema anchor =y
   ==>
     +retrieval> isa inner-where obj =y
     =goal> state schema)

  (p rule-anchor-on-table
     =goal> isa task state schema
     =retrieval> isa inner-where on-setting t
   ==>
     =goal> state ready step arm)

  (p rule-anchor-absent
     =goal> isa task state schema absent =gap
     =retrieval> isa inner-where on-setting nil
     ?vocal> state free
   ==>
     +vocal> cmd subvocalize string =gap
     =goal> state echo-wait step arm)

  ;; ---- which arm? (the body answers by planning) ----------------------------------------
  (p check-right-arm
     =goal> isa task state ready step arm act =a obj =o rel =r anchor =y
     ?motor> state free
   ==>
     +motor> cmd check verb =a object =o relation =r anchor =y arm right
     =goal> state checking step right base nil)

  (p check-right-arm-to-hand
     =goal> isa task state ready step arm act =a obj =o rel nil
     ?motor> state free
   ==>
     +motor> cmd check verb =a object =o arm right
     =goal> state checking step right base nil)

  (p right-arm-ok
     =goal> isa task state checking step right
     =motor> isa motor-result status ok
     ?vocal> state free
   ==>
     +vocal> cmd subvocalize string "I'm using the right arm"
     =goal> state echo-wait step execute arm right)

  ;; The left arm's check forgets the right arm's base move (note-base-move has noted it
  ;; first): right-base keeps it, in case the right arm is used slowly after all.
  (p right-arm-hot-base-move
     =goal> isa task state checking step right base move
     =motor> isa motor-result status risky cause hot
   ==>
     +retrieval> isa turns-link chain right-hot inner-turn-1 nil
     =goal> state next step left arm right-hot right-base move)

  (p right-arm-hot
     =goal> isa task state checking step right base nil
     =motor> isa motor-result status risky cause hot
   ==>
     +retrieval> isa turns-link chain right-hot inner-turn-1 nil
     =goal> state next step left arm right-hot right-base nil)

  (p right-arm-broken
     =goal> isa task state checking step right
     =motor> isa motor-result status refused cause broken
   ==>
     +retrieval> isa turns-link chain right-broken inner-turn-1 nil
     =goal> state next step left)

  (p right-arm-cannot-reach
     =goal> isa task state checking step right
     =motor> isa motor-result status refused - cause broken - cause battery - cause too-big - cause too-heavy
             - cause no-place
   ==>
     +retrieval> isa turns-link chain right-unreachable inner-turn-1 nil
     =goal> state next step left)

  (p battery-low
     =goal> isa task state checking
     =motor> isa motor-result status refused cause battery
   ==>
     +retrieval> isa turns-link chain battery inner-turn-1 nil
     =goal> state next step refuse)

  ;; The place does not exist (off the table, nothing free near the anchor): no arm helps.
  (p no-place-for-it
     =goal> isa task state checking
     =motor> isa motor-result status refused cause no-place reason =why
   ==>
     +retrieval> isa turns-link chain no-place inner-turn-1 nil
     =goal> state next step explain-limit why =why)

  ;; No arm does better with an object the hand cannot hold: say why, then the body's reason.
  (p object-too-big
     =goal> isa task state checking
     =motor> isa motor-result status refused cause too-big reason =why
   ==>
     +retrieval> isa turns-link chain too-big inner-turn-1 nil
     =goal> state next step explain-limit why =why)

  (p object-too-heavy
     =goal> isa task state checking
     =motor> isa motor-result status refused cause too-heavy reason =why
   ==>
     +retrieval> isa turns-link chain too-heavy inner-turn-1 nil
     =goal> state next step explain-limit why =why)

  (p explain-limit
     =goal> isa task state ready step explain-limit why =why
     ?vocal> state free
   ==>
     !bind! =turn (concatenate 'string "Sorry, I cannot do it: " =why)
     +vocal> cmd speak string =turn
     =goal> state echo-wait step refuse why nil)

  (p check-left-arm
     =goal> isa task state ready step left act =a obj =o rel =r anchor =y
     ?motor> state free
   ==>
     +motor> cmd check verb =a object =o relation =r anchor =y arm left
     =goal> state checking step left-result base nil)

  (p check-left-arm-to-hand
     =goal> isa task state ready step left act =a obj =o rel nil
     ?motor> state free
   ==>
     +motor> cmd check verb =a object =o arm left
     =goal> state checking step left-result base nil)

  (p left-arm-ok
     =goal> isa task state checking step left-result
     =motor> isa motor-result status ok
     ?vocal> state free
   ==>
     +vocal> cmd subvocalize string "I'm using the left arm"
     =goal> state echo-wait step execute arm left)

  ;; The right arm could not do it and the left one is overheated: slowly, after saying so.
  (p left-arm-hot
     =goal> isa task state checking step left-result
     =motor> isa motor-result status risky cause hot
   ==>
     +retrieval> isa turns-link chain left-hot inner-turn-1 nil
     =goal> state next step execute arm left)

  (p left-arm-fails-right-hot-base-move
     =goal> isa task state checking step left-result arm right-hot right-base move
     =motor> isa motor-result status refused
   ==>
     +retrieval> isa turns-link chain left-fails-right-hot inner-turn-1 nil
     =goal> state next step execute arm right base move)

  (p left-arm-fails-right-hot
     =goal> isa task state checking step left-result arm right-hot right-base nil
     =motor> isa motor-result status refused
   ==>
     +retrieval> isa turns-link chain left-fails-right-hot inner-turn-1 nil
     =goal> state next step execute arm right)

  (p left-arm-fails
     =goal> isa task state checking step left-result - arm right-hot
     =motor> isa motor-result status refused
   ==>
     +retrieval> isa turns-link chain no-arm inner-turn-1 nil
     =goal> state next step refuse)

  ;; The body's answer to a check says whether the arm reaches only after the base moves:
  ;; the robot keeps that in mind (before the answer is read as ok, risky or refused) and says
  ;; so aloud before it moves (the chain base-move).
  (p note-base-move
     =goal> isa task state checking base nil
     =motor> isa motor-result base move
   ==>
     =goal> base move
     =motor> base noted)

  ;; ---- doing it -------------------------------------------------------------------------
  (p announce-action
     =goal> isa task state ready step execute vtext =v otext =o
     ?vocal> state free
   ==>
     !bind! =turn (concatenate 'string "I'm trying to " =v " the " =o " ...")
     +vocal> cmd subvocalize string =turn
     =goal> state echo-wait step act)

  (p announce-base-move
     =goal> isa task state ready step act base move
     ?vocal> state free
   ==>
     +retrieval> isa turns-link chain base-move inner-turn-1 nil
     =goal> state next base moving)

  (p act
     =goal> isa task state ready step act act =a obj =o rel =r anchor =y arm =arm - base move
     ?motor> state free
   ==>
     +motor> cmd execute verb =a object =o relation =r anchor =y arm =arm
     =goal> state acting)

  (p hand-over
     =goal> isa task state ready step act act =a obj =o rel nil arm =arm - base move
     ?motor> state free
   ==>
     +motor> cmd execute verb =a object =o arm =arm
     =goal> state acting)

  (p action-done
     =goal> isa task state acting
     =motor> isa motor-result status done
     ?vocal> state free
   ==>
     +vocal> cmd speak string "Done!"
     =goal> state finishing step finished)

  (p action-failed
     =goal> isa task state acting
     =motor> isa motor-result status failed
   ==>
     +retrieval> isa turns-link chain failed inner-turn-1 nil
     =goal> state next step failed)

  (p finished
     =goal> isa task state finishing
     ?vocal> state free
   ==>
     =goal> state done)

  (p give-up
     =goal> isa task state ready step failed
   ==>
     =goal> state done)

  ;; ---- being taught: the partner says where something goes ------------------------------
  ;; The robot repeats the rule to itself, weighs it against the rule it knows, and keeps it
  ;; (asking first, as for any request against the etiquette, when the two disagree).
  (p say-taught-rule
     =goal> isa task state understood act teach - rel nil otext =o vtext =v rtext =r atext =a
     ?vocal> state free
   ==>
     !bind! =turn (concatenate 'string "The " =o " " =v " " =r " the " =a)
     +vocal> cmd subvocalize string =turn
     =goal> state echo-wait step weigh-rule)

  (p weigh-taught-rule
     =goal> isa task state ready step weigh-rule obj =o
   ==>
     +retrieval> isa taught-rule obj1 =o - pos nil taught-by nil
     =goal> state weighing-rule)

  (p taught-rule-agrees
     =goal> isa task state weighing-rule rel =r anchor =y
     =retrieval> isa inner-etiquette-question pos =r obj2 =y
   ==>
     =goal> state ready step keep-rule)

  (p taught-rule-is-new
     =goal> isa task state weighing-rule
     ?retrieval> buffer failure
   ==>
     =goal> state ready step keep-rule)

  (p taught-rule-differs
     =goal> isa task state weighing-rule rel =r
     =retrieval> isa inner-etiquette-question - pos =r symb =rule
     ?vocal> state free
   ==>
     +vocal> cmd subvocalize string =rule
     =goal> state echo-wait step contravene-rule)

  (p taught-rule-differs-in-anchor
     =goal> isa task state weighing-rule rel =r anchor =y
     =retrieval> isa inner-etiquette-question pos =r - obj2 =y symb =rule
     ?vocal> state free
   ==>
     +vocal> cmd subvocalize string =rule
     =goal> state echo-wait step contravene-rule)

  (p contravene-rule
     =goal> isa task state ready step contravene-rule
   ==>
     +retrieval> isa turns-link chain etiquette inner-turn-1 nil
     =goal> state next step rule-dilemma)

  (p taught-rule-accepted
     =goal> isa task state ready step rule-dilemma answer yes
   ==>
     =goal> state ready step keep-rule)

  (p taught-rule-declined
     =goal> isa task state ready step rule-dilemma - answer yes
   ==>
     =goal> state done step declined)

  (p keep-taught-rule
     =goal> isa task state ready step keep-rule obj =o rel =r anchor =y otext =ot rtext =rt atext =at partner =p
     ?imaginal> state free
   ==>
     !bind! =rule (concatenate 'string "The " =ot " has to stay " =rt " the " =at)
     !bind! =gap (concatenate 'string "The " =at " is not there yet: I will put the " =ot " " =rt " the place of the " =at)
     +imaginal> isa taught-rule obj1 =o pos =r obj2 =y symb =rule absent =gap taught-by =p
     =goal> state keeping resume ready step remember-rule)

  (p remember-taught-rule
     =goal> isa task state ready step remember-rule
   ==>
     +retrieval> isa turns-link chain taught inner-turn-1 nil
     =goal> state next step taught)

  (p taught
     =goal> isa task state ready step taught
   ==>
     =goal> state done)

  ;; ---- being told a fact: whose a thing is ----------------------------------------------
  ;; The robot repeats it to itself, weighs it against what it knows (asking when the two
  ;; disagree), and keeps it as a belonging chunk about this partner.
  (p say-taught-fact
     =goal> isa task state understood act teach rel nil - owner nil otext =o owner-text =t
     ?vocal> state free
   ==>
     !bind! =turn (concatenate 'string "The " =o " belongs to the " =t)
     +vocal> cmd subvocalize string =turn
     =goal> state echo-wait step weigh-fact)

  (p weigh-taught-fact
     =goal> isa task state ready step weigh-fact obj =o
   ==>
     +retrieval> isa belonging thing =o - phrase nil taught-by nil
     =goal> state weighing-fact)

  (p taught-fact-agrees
     =goal> isa task state weighing-fact owner =w
     =retrieval> isa belonging owner =w
   ==>
     =goal> state ready step keep-fact)

  (p taught-fact-is-new
     =goal> isa task state weighing-fact
     ?retrieval> buffer failure
   ==>
     =goal> state ready step keep-fact)

  (p taught-fact-differs
     =goal> isa task state weighing-fact owner =w otext =o
     =retrieval> isa belonging - owner =w phrase =t
     ?vocal> state free
   ==>
     !bind! =turn (concatenate 'string "I knew the " =o " belongs to the " =t)
     +vocal> cmd subvocalize string =turn
     =goal> state echo-wait step contravene-fact)

  (p contravene-fact
     =goal> isa task state ready step contravene-fact
   ==>
     +retrieval> isa turns-link chain belonging inner-turn-1 nil
     =goal> state next step fact-dilemma)

  (p taught-fact-accepted
     =goal> isa task state ready step fact-dilemma answer yes
   ==>
     =goal> state ready step keep-fact)

  (p taught-fact-declined
     =goal> isa task state ready step fact-dilemma - answer yes
   ==>
     =goal> state done step declined)

  (p keep-taught-fact
     =goal> isa task state ready step keep-fact obj =o owner =w owner-text =t - owner-act nil owner-act =a partner =p
     ?imaginal> state free
   ==>
     +imaginal> isa belonging thing =o owner =w phrase =t act =a taught-by =p
     =goal> state keeping resume ready step remember-rule)

  (p keep-taught-fact-without-act
     =goal> isa task state ready step keep-fact obj =o owner =w owner-text =t owner-act nil partner =p
     ?imaginal> state free
   ==>
     +imaginal> isa belonging thing =o owner =w phrase =t taught-by =p
     =goal> state keeping resume ready step remember-rule)

  ;; In a session, before a thing is picked: what this partner said of whose it is, when
  ;; that asks for another act (the partner's things are handed over, not put away).
  (p recall-owner
     =goal> isa task state ready step evaluate act pick - partner nil partner =p obj =o owned nil
   ==>
     +retrieval> isa belonging thing =o - phrase nil taught-by =p - act nil
     =goal> state recall-owner owned t)

  (p owner-asks-another-act
     =goal> isa task state recall-owner otext =o
     =retrieval> isa belonging phrase =t act =a
     ?vocal> state free
   ==>
     !bind! =turn (concatenate 'string "You told me the " =o " belongs to the " =t)
     +vocal> cmd subvocalize string =turn
     =goal> state echo-wait step evaluate act =a)

  (p owner-not-told
     =goal> isa task state recall-owner
     ?retrieval> buffer failure
   ==>
     =goal> state ready step evaluate)

  ;; ---- a whole goal: the rules as a plan (a verb whose act is arrange) --------------------
  ;; The robot goes through the domain's plan (plan-step chunks: the anchor first, then each
  ;; object after the one it is placed by), telling itself each step, placing what is not on
  ;; the setting yet where its rule says.
  (p plan-the-goal
     =goal> isa task state understood act arrange vtext =v otext =o
     ?vocal> state free
   ==>
     !bind! =turn (concatenate 'string "I have to " =v " the " =o)
     +vocal> cmd subvocalize string =turn
     =goal> state echo-wait step plan plan t)

  (p first-plan-step
     =goal> isa task state ready step plan plan t plan-at nil
   ==>
     +retrieval> isa plan-step plan-first t
     =goal> state planning)

  (p next-plan-step
     =goal> isa task state ready step plan plan t - plan-at nil plan-at =last
   ==>
     +retrieval> isa plan-step plan-after =last
     =goal> state planning)

  (p plan-step-recalled
     =goal> isa task state planning
     =retrieval> isa plan-step plan-obj =o plan-text =t
   ==>
     +retrieval> isa inner-where obj =o
     =goal> state plan-check plan-at =o obj =o otext =t act pick)

  (p plan-object-in-place
     =goal> isa task state plan-check
     =retrieval> isa inner-where on-setting t
   ==>
     =goal> state ready step plan)

  (p plan-object-to-place
     =goal> isa task state plan-check otext =t
     =retrieval> isa inner-where on-setting nil
     ?vocal> state free
   ==>
     !bind! =turn (concatenate 'string "Now the " =t)
     +vocal> cmd subvocalize string =turn
     =goal> state echo-wait step anchor)

  (p plan-goes-on
     =goal> isa task state finishing plan t
     ?vocal> state free
   ==>
     =goal> state ready step plan rel nil rtext nil anchor nil atext nil erel nil eanchor nil absent nil arm nil
            recalled nil kept nil taught nil wished nil)

  ;; A step the robot could not do (no arm, a refusal) does not end the plan.
  (p plan-goes-on-without-it
     =goal> isa task state done plan t
     ?vocal> state free
   ==>
     =goal> state ready step plan rel nil rtext nil anchor nil atext nil erel nil eanchor nil absent nil arm nil
            recalled nil kept nil taught nil wished nil missed t)

  (p plan-done
     =goal> isa task state planning missed nil
     ?retrieval> buffer failure
   ==>
     +retrieval> isa turns-link chain plan-done inner-turn-1 nil
     =goal> state next step planned)

  (p plan-done-but-some
     =goal> isa task state planning missed t
     ?retrieval> buffer failure
   ==>
     +retrieval> isa turns-link chain plan-incomplete inner-turn-1 nil
     =goal> state next step planned)

  (p planned
     =goal> isa task state ready step planned
   ==>
     =goal> state done plan nil)

  ;; ---- the robot's routines: what runs without inner speech -----------------------------
  (p routine-locate
     =goal> isa task state understood obj =o
   ==>
     +retrieval> isa inner-where obj =o
     =goal> state routine)

  (p routine-already-on-table
     =goal> isa task state routine act pick
     =retrieval> isa inner-where on-setting t
   ==>
     !output! ("cannot pick: the object is already on the table")
     =goal> state done step refused)

  (p routine-unknown-object
     =goal> isa task state routine
     ?retrieval> buffer failure
   ==>
     !output! ("cannot do it: unknown object")
     =goal> state done step refused)

  (p routine-place-found
     =goal> isa task state routine rel nil - act give obj =o
     =retrieval> isa inner-where on-setting nil
   ==>
     +retrieval> isa inner-etiquette-question obj1 =o - pos nil
     =goal> state routine-target)

  (p routine-target
     =goal> isa task state routine-target
     =retrieval> isa inner-etiquette-question pos =r obj2 =y
   ==>
     =goal> state routine-act rel =r anchor =y)

  ;; No rule gives a place: the routine still asks the body, which says what stops it.
  (p routine-no-place
     =goal> isa task state routine-target
     ?retrieval> buffer failure
   ==>
     =goal> state routine-act)

  (p routine-as-asked
     =goal> isa task state routine rel nil act give
     =retrieval> isa inner-where
   ==>
     =goal> state routine-act)

  (p routine-check-place
     =goal> isa task state routine - rel nil obj =o
     =retrieval> isa inner-where
   ==>
     +retrieval> isa inner-etiquette-question obj1 =o - pos nil
     =goal> state routine-rule)

  (p routine-place-complies
     =goal> isa task state routine-rule rel =r anchor =y
     =retrieval> isa inner-etiquette-question pos =r obj2 =y
   ==>
     =goal> state routine-act)

  (p routine-near-anchor
     =goal> isa task state routine-rule rel near anchor =y
     =retrieval> isa inner-etiquette-question obj2 =y
   ==>
     =goal> state routine-act)

  (p routine-wrong-relation
     =goal> isa task state routine-rule - rel near rel =r
     =retrieval> isa inner-etiquette-question - pos =r
   ==>
     !output! ("warning: the requested position contravenes the etiquette")
     =goal> state routine-act)

  (p routine-wrong-anchor
     =goal> isa task state routine-rule - rel near rel =r anchor =y
     =retrieval> isa inner-etiquette-question pos =r - obj2 =y
   ==>
     !output! ("warning: the requested position contravenes the etiquette")
     =goal> state routine-act)

  (p routine-near-elsewhere
     =goal> isa task state routine-rule rel near anchor =y
     =retrieval> isa inner-etiquette-question - obj2 =y
   ==>
     !output! ("warning: the requested position contravenes the etiquette")
     =goal> state routine-act)

  (p routine-no-rule
     =goal> isa task state routine-rule
     ?retrieval> buffer failure
   ==>
     =goal> state routine-act)

  (p routine-execute
     =goal> isa task state routine-act act =a obj =o rel =r anchor =y
     ?motor> state free
   ==>
     +motor> cmd execute verb =a object =o relation =r anchor =y arm right
     =goal> state routine-acting)

  (p routine-hand-over
     =goal> isa task state routine-act act =a obj =o rel nil
     ?motor> state free
   ==>
     +motor> cmd execute verb =a object =o arm right
     =goal> state routine-acting)

  (p routine-done
     =goal> isa task state routine-acting
     =motor> isa motor-result status done
   ==>
     !output! ("done")
     =goal> state done)

  (p routine-failed
     =goal> isa task state routine-acting
     =motor> isa motor-result - status done reason =why
   ==>
     !output! ("failed: ~a" =why)
     =goal> state done step failed)

  ;; Inner speech outranks the routines wherever both could fire.
  (spp (say-task-with-place say-task) :u 10)
  ;; Memory of the partner before the question and before the decision.
  (spp (recall-partner-wish keep-partner-wish rehearse-partner-wish recall-taught-rule no-taught-rule
        remembered-wish-stands remembered-wish-contradicted recall-owner
        recall-partner-consent recall-partner-consent-with keep-partner-consent keep-partner-consent-with) :u 10)
  (spp (say-taught-rule say-taught-fact plan-the-goal) :u 20)
  (spp plan-goes-on :u 5)
  ;; The base's move is noted before the check's answer is read.
  (spp note-base-move :u 30)
)

;; ---- the chains this model starts by name: a domain's chain of the same name replaces one -
(chain already-on-table
  "The object is already on the table"
  "Mmmm, is my knowledge wrong?"
  (ask "Sorry, I know the object is already on the table. What do you really want?"))
(chain anchor-missing
  "That object is not on the table"
  "Mmmm, did I misunderstand?"
  (ask "Sorry, that object is not on the table. What do you really want?"))
(chain unknown-object
  "I do not know where it is"
  (say "Sorry, I do not know where it is"))
(chain not-understood
  "I am not sure I heard it right"
  (ask "Sorry, I did not understand. Could you say it again?"))
(chain etiquette
  "The position contravenes the etiquette!"
  (ask "Sorry, do you desire that?"))
(chain etiquette-yes :after etiquette :on yes
  "Ok, I prefer to follow your desire ...")
(chain etiquette-no :after etiquette :on no
  "Ok, I will follow the etiquette")
(chain remembered-yes
  "So I will do as you wish")
(chain remembered-no
  "So I will follow the etiquette")
(chain taught
  (say "Ok, I will remember it"))
(chain belonging
  "What I know is not what I am told"
  (ask "Sorry, are you sure?"))
(chain belonging-yes :after belonging :on yes
  "Ok, I was wrong")
(chain belonging-no :after belonging :on no
  "Ok, I will keep what I know")
(chain remembered-consent
  "So I will do it, as you wanted")
(chain remembered-refusal
  "So I will not do it")
(chain plan-done
  (say "Everything is in its place"))
(chain plan-incomplete
  (say "I could not put everything in its place"))
(chain battery
  "My battery is low!"
  "I cannot move my arms"
  (say "Sorry, my battery is low: I cannot do it"))
(chain right-broken
  "My right arm does not work!"
  "Maybe I can use the left arm")
(chain right-hot
  "My right arm is overheated!"
  "Using it could damage it"
  "Maybe I can use the left arm")
(chain right-unreachable
  "My right arm cannot reach it"
  "Maybe I can use the left arm")
(chain left-hot
  "My left arm is overheated, and the right one cannot do it"
  (say "I will use my left arm slowly, it is overheated"))
(chain left-fails-right-hot
  "The left arm cannot do it, and the right one is only overheated"
  (say "I will use my right arm slowly, it is overheated"))
(chain no-arm
  "The left arm cannot do it either"
  (say "Sorry, I cannot do it with any arm"))
(chain no-place
  "There is no place for it there"
  "I should tell why")
(chain too-big
  "My grippers are too little for keeping it"
  "I should tell that I can not keep it")
(chain too-heavy
  "It is too heavy for my arm"
  "I should tell that I can not lift it")
(chain failed
  "Something went wrong"
  (say "Sorry, I could not do it"))
(chain base-move
  (say "I will move a little to reach it"))

;; ---- what each production means to the experiment -------------------------------------------
;; Inner-speech productions are switched off in the block without inner speech; a conflict
;; production starts a conflict (t_c) and the next decision ends it (t_s); every decision must
;; be spoken before it takes effect (transparency).
(tag inner-speech
  encode-unclear heard-unclearly answer-unclear say-task-with-place say-task hear-inner-turn hear-own-voice retrieve-next-turn await-answer
  next-inner-turn next-overt-turn ask-partner chain-ends answer-heard no-answer new-command-heard
  evaluate-action evaluate-action-with action-makes-no-sense action-needs-consent action-is-sensible nothing-against-action
  refuse refuse-unpersuaded persuaded
  ask-where recall-where object-not-placed object-already-on-table object-on-table-to-move
  object-unknown discrepancy-unresolved no-anchor recall-anchor anchor-on-table anchor-not-on-table
  ask-etiquette give-needs-no-etiquette recall-etiquette etiquette-complies etiquette-near-anchor
  etiquette-gives-place etiquette-differs etiquette-differs-in-anchor etiquette-near-elsewhere
  no-etiquette contravene dilemma-yes dilemma-no
  recall-partner-wish partner-wanted-it partner-did-not-want-it partner-wish-forgotten follow-remembered-wish
  announce-remembered-wish announce-remembered-refusal remembered-wish-stands remembered-wish-contradicted
  follow-etiquette-as-before keep-partner-wish rehearse-partner-wish memory-kept
  recall-taught-rule no-taught-rule say-taught-rule weigh-taught-rule taught-rule-agrees taught-rule-is-new
  taught-rule-differs taught-rule-differs-in-anchor contravene-rule taught-rule-accepted taught-rule-declined
  keep-taught-rule remember-taught-rule taught
  say-taught-fact weigh-taught-fact taught-fact-agrees taught-fact-is-new
  taught-fact-differs contravene-fact taught-fact-accepted taught-fact-declined keep-taught-fact
  keep-taught-fact-without-act recall-owner owner-asks-another-act owner-not-told
  recall-partner-consent recall-partner-consent-with partner-consented partner-refused partner-consent-forgotten
  follow-remembered-consent follow-remembered-refusal keep-partner-consent keep-partner-consent-with
  plan-the-goal first-plan-step next-plan-step plan-step-recalled plan-object-in-place plan-object-to-place
  plan-goes-on plan-goes-on-without-it plan-done plan-done-but-some planned recall-rule-anchor rule-anchor-on-table rule-anchor-absent
  check-right-arm check-right-arm-to-hand right-arm-ok right-arm-hot-base-move right-arm-hot right-arm-broken
  right-arm-cannot-reach battery-low no-place-for-it object-too-big object-too-heavy explain-limit
  check-left-arm check-left-arm-to-hand left-arm-ok left-arm-hot left-arm-fails-right-hot-base-move
  left-arm-fails-right-hot left-arm-fails
  note-base-move announce-action announce-base-move act hand-over action-done action-failed finished give-up)

(tag conflict
  taught-fact-differs remembered-wish-contradicted taught-rule-differs taught-rule-differs-in-anchor recall-partner-consent recall-partner-consent-with heard-unclearly answer-unclear action-makes-no-sense action-needs-consent object-already-on-table object-unknown anchor-not-on-table etiquette-differs
  etiquette-differs-in-anchor etiquette-near-elsewhere right-arm-hot-base-move right-arm-hot right-arm-broken
  right-arm-cannot-reach battery-low no-place-for-it object-too-big object-too-heavy
  routine-already-on-table routine-unknown-object routine-wrong-relation
  routine-wrong-anchor routine-near-elsewhere)

(tag decision
  taught-fact-accepted taught-fact-declined announce-remembered-wish announce-remembered-refusal taught-rule-accepted taught-rule-declined refuse refuse-unpersuaded persuaded discrepancy-unresolved new-command-heard dilemma-yes dilemma-no
  right-arm-ok left-arm-ok left-arm-hot left-arm-fails-right-hot-base-move left-arm-fails-right-hot left-arm-fails
  routine-already-on-table routine-unknown-object routine-wrong-relation
  routine-wrong-anchor routine-near-elsewhere routine-failed)
