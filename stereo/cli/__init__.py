"""The stereo package's commands (``calibrate``, ``disparity``, ``measure``) and the helpers
every package's command modules share (:mod:`stereo.cli.common`)."""
