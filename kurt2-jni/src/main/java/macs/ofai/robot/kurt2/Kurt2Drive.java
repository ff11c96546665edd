package macs.ofai.robot.kurt2;

import java.util.Locale;

/**
 * The driver from the command line, against a real base or the simulator on a SocketCAN interface:
 * {@code Kurt2Drive [--interface can0] [--geometry indoor|outdoor] [--speed 0.2] [--turn-rate 0.8]
 * (--square SIDE | --straight METRES | --turn RADIANS | --watch SECONDS)}. Prints the odometry
 * pose as {@code pose <x> <y> <theta>} at the end, and sends the hard stop on exit.
 */
public final class Kurt2Drive {
    private Kurt2Drive() {
    }

    public static void main(String[] args) throws Exception {
        String iface = "can0";
        String geometry = "indoor";
        double speed = 0.2;
        double turnRate = 0.8;
        String action = null;
        double amount = 0;
        for (int i = 0; i < args.length; i++) {
            switch (args[i]) {
                case "--interface" -> iface = Kurt2Simulator.value(args, ++i);
                case "--geometry" -> geometry = Kurt2Simulator.value(args, ++i);
                case "--speed" -> speed = Double.parseDouble(Kurt2Simulator.value(args, ++i));
                case "--turn-rate" -> turnRate = Double.parseDouble(Kurt2Simulator.value(args, ++i));
                case "--square", "--straight", "--turn", "--watch" -> {
                    action = args[i];
                    amount = Double.parseDouble(Kurt2Simulator.value(args, ++i));
                }
                default -> action = null;
            }
        }
        if (action == null) {
            System.err.println("usage: Kurt2Drive [--interface can0] [--geometry indoor|outdoor] [--speed M/S]"
                    + " [--turn-rate RAD/S] (--square SIDE | --straight METRES | --turn RADIANS | --watch SECONDS)");
            System.exit(2);
        }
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
