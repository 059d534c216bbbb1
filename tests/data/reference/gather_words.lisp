;; Hear words, look each one up, gather them into a sentence held in a global variable, and say
;; the sentence: the Lisp a speaking model writes around and inside its productions.
(clear-all)

(defun join-words (words)
  "The words of a list with one space between them."
  (let ((result ""))
    (dolist (w words)
      (cond ((not (stringp w)) nil)
            ((string= result "") (setq result w))
            (t (setq result (concatenate 'string result " " w)))))
    result))

(setq *sentence* "")
(setq *spoken* " ")
(defvar *words* nil)
(defparameter *heard* 0)
(defvar *first*)

(define-model gather-words
  (sgp :esc t :lf 0.05 :trace-detail high)
  (chunk-type listen state n said)
  (chunk-type meaning word sense level)
  (add-dm (g isa listen state waiting n 0)
          (m1 isa meaning word "bring" sense bring level 1.0)
          (m2 isa meaning word "it" sense it level 2.0)
          (m3 isa meaning word "here" sense here level 3.0))
  (goal-focus g)

  (p attend
     =goal> isa listen state waiting
     =aural-location> isa audio-event location external
     ?aural> state free
     ==>
     +aural> event =aural-location
     =goal> state hearing)

  ;; the request asks for the word in upper case and for an integer level where the chunks
  ;; hold floats: strings match without regard to case, and 1 equals 1.0
  (p recall-meaning
     =goal> isa listen state hearing n =n
     =aural> isa sound content =w
     ==>
     !bind! =upper (string-upcase =w)
     !bind! =next (+ =n 1)
     +retrieval> isa meaning word =upper level =next
     =goal> state recalling n =next)

  (p understood
     =goal> isa listen state recalling n =n
     =retrieval> isa meaning word =w sense =s
     ==>
     !eval! (push =w *words*)
     !eval! (incf *heard*)
     !eval! (setq *sentence* (string-upcase (join-words (reverse *words*))))
     !eval! (setq *spoken* (concatenate 'string *spoken* " " =w))
     !bind! =said *sentence*
     !bind! =first (write-to-string (eq =s 'bring))
     !eval! (when (= =n 1) (setq *first* =first))
     !output! (word =n is =s first =first)
     =goal> state waiting said =said)

  ;; the goal counted in integers; the test is a float, and the sentence is in upper case
  (p say-it
     =goal> isa listen state waiting n 3.0 said "bring it here"
     ?vocal> state free
     !eval! (string-equal *first* "t")
     ==>
     !bind! =line (format nil "~a (~a words,~a)" *sentence* *heard* *spoken*)
     +vocal> isa speak string =line
     =goal> state done))
