"""Keyboard teleoperation for footd's live command endpoint (host/include/sf/host/command_endpoint.h)."""
