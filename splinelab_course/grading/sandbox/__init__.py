"""The sandbox a submission runs in: ``jail`` (namespaces, an unprivileged user, limits),
``runner`` (runs the student's cells and answers the judge's questions) and ``wire`` (answers as
plain data). It imports only the standard library; the runner adds numpy in the jail."""
