"""A progress object for the tests: never cancelled, keeps every (fraction, message) it hears."""


class RecordingProgress:
    def __init__(self):
        self.seen: list[tuple[float, str]] = []

    def is_canceled(self) -> bool:
        return False

    def report(self, fraction: float, message: str = "") -> None:
        self.seen.append((fraction, message))

    @property
    def fractions(self) -> list[float]:
        return [fraction for fraction, _ in self.seen]
