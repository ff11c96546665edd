package macs.ofai.tools;

import java.io.Serial;

/**
 * A module parameter is missing, unknown or of the wrong form. The message names the config file
 * and line (where the parameters came from a file) and the parameter.
 */
public class ParameterException extends IllegalArgumentException {
    @Serial
    private static final long serialVersionUID = 1L;

    private final String parameter;

    public ParameterException(String parameter, String message) {
        super(message);
        this.parameter = parameter;
    }

    public ParameterException(String parameter, String message, Throwable cause) {
        super(message, cause);
        this.parameter = parameter;
    }

    /** The name of the parameter at fault (null where the fault is not one parameter's). */
    public String getParameter() {
        return parameter;
    }
}
