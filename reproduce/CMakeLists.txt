# reproduce targets
