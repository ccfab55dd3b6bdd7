"""ReqIF 1.0 for DOORS, Polarion and StrictDoc: what a file holds, its export and its import."""
