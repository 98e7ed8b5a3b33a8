(define (domain lights)
  (:requirements :typing :universal-preconditions :negative-preconditions)
  (:types room)
  (:predicates (lit ?r - room) (done))
  (:action switch-on
    :parameters (?r - room)
    :precondition (not (lit ?r))
    :effect (lit ?r))
  (:action finish
    :parameters ()
    :precondition (forall (?r - room) (lit ?r))
    :effect (done)))
