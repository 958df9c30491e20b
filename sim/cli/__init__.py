"""The simulator's commands: ``render``, ``scenarios``, ``calib-session``, ``episode``, ``run``
and ``tune`` (dispatched by :mod:`stereo.console`)."""
