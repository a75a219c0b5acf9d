"""Control of the front axle's valves: the laws, the valves and the loop of a controlled run.

A controlled run (``tr.simulate(..., control=...)``; docs/model.md section 16) puts
proportional valves 5 and 7 in series with the strut's throttles 6 and 8 in every circuit (the
planar strut's one, each of the spatial model's two cylinders apart) and sets them at a fixed
rate from the strut's signals::

    ctl = tr.control.Control(tr.control.Skyhook(gain="4 kN s/m"), rate="500 Hz")
    res = tr.simulate(None, road, 2.0, case="IV", control=ctl)
    res.control.commands["valve5"]          # what the law asked, per update

The laws (:mod:`~tractor_ride.control.laws`): :class:`Passive`, :class:`Skyhook`,
:class:`Groundhook`, :class:`Hybrid`, :class:`ADD`, or a controller of one's own (a callable
``f(t, signals) -> commands`` or an object with ``reset()`` and ``step(t, signals)``). The
valves and sensors (:mod:`~tractor_ride.control.loop`): :class:`Valve`, :class:`Sensors`,
:class:`Control`; what the controller did: :class:`ControlRecord`. Level control and load
changes (:mod:`~tractor_ride.control.levelling`): :class:`Levelling`, :class:`Lift`::

    res = tr.simulate(None, road, 2.0, levelling=tr.control.Levelling("1 L/min"),
                      events=[tr.control.Lift(at="5 s", stroke="50 mm")])
    res.control.pump["strut"]              # the pump's flow per update
"""

from .laws import ADD, Groundhook, Hybrid, Law, Passive, Skyhook
from .levelling import FrontLoad, Levelling, Lift
from .loop import Control, ControlRecord, Sensors, Valve, Valve10

__all__ = ["Law", "Passive", "Skyhook", "Groundhook", "Hybrid", "ADD", "Valve", "Valve10", "Sensors",
           "Control", "ControlRecord", "Levelling", "Lift", "FrontLoad"]
