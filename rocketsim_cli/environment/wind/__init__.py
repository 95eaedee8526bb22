"""Wind as a horizontal vector against height above ground."""
