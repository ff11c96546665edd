package macs.ofai.robot.kurt2;

import java.util.List;
import java.util.Locale;

import macs.ofai.learning.command.CommandLine;

/**
 * The driver from the command line, against a real base or the simulator on a SocketCAN interface:
 * {@code Kurt2Drive [--interface can0] [--geometry indoor|outdoor] [--speed 0.2] [--turn-rate 0.8]
 * (--square SIDE | --straight METRES | --turn RADIANS | --watch SECONDS)}. Prints the odometry
 * pose as {@code pose <x> <y> <theta>} at the end, and sends the hard stop on exit.
 */
public final class Kurt2Drive {
    private Kurt2Drive() {
    }

    private static final String NUMBER = "-?[0-9]+(\\.[0-9]*)?";
    private static final CommandLine.Option INTERFACE = CommandLine.Option.value("--interface", "IF",
            "the base's SocketCAN interface (default can0)");
    private static final CommandLine.Option GEOMETRY = CommandLine.Option.value("--geometry", "indoor|outdoor",
            "indoor|outdoor", "the base's wheels (default indoor)");
    private static final CommandLine.Option SPEED = CommandLine.Option.value("--speed", "M/S", NUMBER,
            "driving speed (default 0.2)");
    private static final CommandLine.Option TURN_RATE = CommandLine.Option.value("--turn-rate", "RAD/S", NUMBER,
            "turning speed (default 0.8)");
    private static final List<CommandLine.Option> MOVES = List.of(
            CommandLine.Option.value("--square", "SIDE", NUMBER, "drive a square of SIDE metres"),
            CommandLine.Option.value("--straight", "METRES", NUMBER, "drive straight on"),
            CommandLine.Option.value("--turn", "RADIANS", NUMBER, "turn on the spot"),
            CommandLine.Option.value("--watch", "SECONDS", NUMBER, "only print the pose every second"));
    /** The command, declared once: its parsing and usage come from here. */
    static final CommandLine COMMAND = new CommandLine("Kurt2Drive", java.util.stream.Stream.concat(
            List.of(INTERFACE, GEOMETRY, SPEED, TURN_RATE).stream(), MOVES.stream()).toList(), List.of());

    public static void main(String[] args) throws Exception {
        String usage = COMMAND.usage("usage: ", "                  ") + "  (one move)\n" + CommandLine.help(List.of(COMMAND));
        CommandLine.Parsed p = COMMAND.parseOrExit(args, usage);
        List<CommandLine.Option> given = MOVES.stream().filter(m -> p.has(m.name())).toList();
        if (given.size() != 1) {
            System.err.println("Kurt2Drive: give one move of --square, --straight, --turn, --watch"
                    + (given.isEmpty() ? "" : ", not " + given.stream().map(CommandLine.Option::name).toList())
                    + "\n" + usage);
            System.exit(2);
            return;
        }
        String iface = p.value(INTERFACE.name()).orElse("can0");
        String geometry = p.value(GEOMETRY.name()).orElse("indoor");
        double speed = Double.parseDouble(p.value(SPEED.name()).orElse("0.2"));
        double turnRate = Double.parseDouble(p.value(TURN_RATE.name()).orElse("0.8"));
        String action = given.get(0).name();
        double amount = Double.parseDouble(p.value(action).orElseThrow());
        Kurt2 base = Kurt2.open(iface, Kurt2Geometry.named(geometry));
        Runtime.getRuntime().addShutdownHook(new Thread(() -> {
            try {
                base.close();
            } catch (CanException e) {
                System.err.println(e.getMessage());
            }
        }));
        try {
            Kurt2Moves moves = new Kurt2Moves(base, speed, turnRate);
            switch (action) {
                case "--square" -> moves.square(amount);
                case "--straight" -> moves.straight(amount);
                case "--turn" -> moves.turn(amount);
                default -> {
                    long end = System.nanoTime() + (long) (amount * 1e9);
                    while (System.nanoTime() < end) {
                        Thread.sleep(1000);
                        print(base);
                    }
                }
            }
            print(base);
        } finally {
            base.close();
        }
    }

    private static void print(Kurt2 base) {
        Odometry.Pose p = base.pose();
        System.out.println(String.format(Locale.ROOT, "pose %.6f %.6f %.6f frames %d state %s", p.x(), p.y(), p.theta(),
                base.framesReceived(), base.state()));
        System.out.flush();
    }
}
