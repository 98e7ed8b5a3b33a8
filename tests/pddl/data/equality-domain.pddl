(define (domain tour)
  (:requirements :typing :equality :negative-preconditions)
  (:types place)
  (:predicates (at ?p - place) (visited ?p - place))
  (:action go
    :parameters (?from ?to - place)
    :precondition (and (at ?from) (not (= ?from ?to)))
    :effect (and (at ?to) (not (at ?from)) (visited ?to))))
