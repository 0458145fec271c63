"""The studio: a machine file authored live in the browser, re-run on every save and every slider move."""
