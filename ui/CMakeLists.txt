# ui: added by the viewer issue
