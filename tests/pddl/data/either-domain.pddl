(define (domain garage)
  (:requirements :typing)
  (:types car bike boat - object spot)
  (:predicates (parked ?v - (either car bike) ?s - spot) (moored ?b - boat ?s - spot))
  (:action park
    :parameters (?v - (either car bike) ?from ?to - spot)
    :precondition (parked ?v ?from)
    :effect (and (parked ?v ?to) (not (parked ?v ?from)))))
