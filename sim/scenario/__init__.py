"""Scenario files: the schema (:mod:`~sim.scenario.schema`, pydantic models that import no
behaviour), loading with ``extends`` and variants (:mod:`~sim.scenario.loading`) and the
registry of released ids (:mod:`~sim.scenario.registry`)."""
