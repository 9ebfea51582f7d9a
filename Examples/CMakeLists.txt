# Example programs
